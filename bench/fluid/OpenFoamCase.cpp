#include "OpenFoamCase.hpp"

#include <filesystem>
#include <fstream>

namespace systole::bench {
namespace {

const char* kHeader = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n";

void write(const std::string& path, const std::string& object, const std::string& body,
           const std::string& cls = "dictionary") {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path);
  out << "FoamFile { version 2.0; format ascii; class " << cls << "; object " << object << "; }\n"
      << body;
  (void)kHeader;
}

} // namespace

void writeOpenFoamCase(const std::string& dir, const PipeCase& pipe) {
  const double end = pipe.dt * pipe.steps;
  write(dir + "/system/controlDict", "controlDict",
        "application pimpleFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\n"
        "endTime " + std::to_string(end) + ";\ndeltaT " + std::to_string(pipe.dt) +
        ";\nwriteControl timeStep;\nwriteInterval " + std::to_string(pipe.steps) +
        ";\npurgeWrite 0;\nwriteFormat ascii;\nwritePrecision 8;\nrunTimeModifiable false;\n"
        "adjustTimeStep no;\n");
  write(dir + "/system/fvSchemes", "fvSchemes",
        "ddtSchemes { default backward; }\ngradSchemes { default Gauss linear; }\n"
        "divSchemes { default none; div(phi,U) Gauss linear; "
        "div((nuEff*dev2(T(grad(U))))) Gauss linear; }\n"
        "laplacianSchemes { default Gauss linear corrected; }\n"
        "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n");
  const std::string tol = std::to_string(pipe.tolerance);
  write(dir + "/system/fvSolution", "fvSolution",
        "solvers {\n  p { solver GAMG; smoother GaussSeidel; tolerance " + tol +
        "; relTol 0; }\n  pFinal { $p; }\n"
        "  \"(U|UFinal)\" { solver smoothSolver; smoother symGaussSeidel; tolerance " + tol +
        "; relTol 0; }\n}\n"
        "PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; "
        "pRefCell 0; pRefValue 0; }\n");
  write(dir + "/constant/transportProperties", "transportProperties",
        "transportModel Newtonian;\nnu " + std::to_string(pipe.kinematicViscosity) + ";\n");
  write(dir + "/constant/turbulenceProperties", "turbulenceProperties", "simulationType laminar;\n");
  write(dir + "/0/U", "U",
        "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\nboundaryField {\n"
        "  inlet { type fixedValue; value uniform (0 0 " + std::to_string(pipe.inletVelocity) +
        "); }\n  outlet { type zeroGradient; }\n  wall { type noSlip; }\n}\n",
        "volVectorField");
  write(dir + "/0/p", "p",
        "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\nboundaryField {\n"
        "  inlet { type zeroGradient; }\n  outlet { type fixedValue; value uniform 0; }\n"
        "  wall { type zeroGradient; }\n}\n",
        "volScalarField");
}

} // namespace systole::bench
