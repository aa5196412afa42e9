#pragma once
// What every element kernel of the Navier–Stokes solver takes and gives (TaylorHoodKernel,
// StabilizedP1Kernel): the cell's corners and nodal fields in, the local residual and (optionally)
// its derivative out. A kernel is a class with
//   static constexpr int kVelocityNodes, kPressureNodes, kSize;
//   using LocalMatrix (kSize², row-major), LocalVector (kSize), Values = CellValues<Dim, kVelocityNodes>;
//   double evaluate(const Values&, const KernelCoefficients&, LocalVector&, LocalMatrix*) const;
// returning the cell's signed volume × d! (≤ 0: inverted, nothing evaluated). Local unknown order:
// velocity component i of local node a at i·kVelocityNodes + a, then the vertex pressures.
// CellAssembly runs any such kernel over the mesh; sizes are compile-time so that the element
// arrays live on the stack and Eigen unrolls the hot loop.
#include <Eigen/Dense>

namespace systole::fluid::ns {

struct KernelCoefficients {
  double density = 1.0;   ///< ρ [kg/m³]
  double viscosity = 1.0; ///< μ [Pa s]
  double alpha = 0.0;     ///< α0/Δt [1/s]; 0 for a steady problem
  double timeStep = 0.0;  ///< Δt [s] (stabilization parameters); 0 for a steady problem
  bool convection = true; ///< false: Stokes
  bool newton = true;     ///< false: Picard (drops ∂/∂u of the convecting velocity)
};

template <int Dim, int VelocityNodes>
struct CellValues {
  using NodeValues = Eigen::Matrix<double, VelocityNodes, Dim>;
  Eigen::Matrix<double, Dim, Dim + 1> corners; ///< positive orientation
  NodeValues u;         ///< velocity iterate
  NodeValues advecting; ///< the velocity that convects: u itself, or its extrapolation (semi-implicit)
  NodeValues w;         ///< mesh velocity
  NodeValues h;         ///< BDF history Σ α_k u^k/Δt
  Eigen::Matrix<double, Dim + 1, 1> p; ///< vertex pressures
};

} // namespace systole::fluid::ns
