#include "QuantitiesReport.hpp"

#include "common/Error.hpp"
#include "quantities/QuantitiesCsv.hpp"
#include "quantities/QuantityTable.hpp"

namespace systole::launcher {

bool reportQuantities(const config::Scene& scene, const std::string& outputDir, std::ostream& out, std::ostream& err) {
  const auto results = quantities::evaluateAll(scene.output.quantities, outputDir);
  const std::string csv = outputDir + "/quantities.csv";
  try {
    quantities::writeQuantitiesCsv(csv, results);
  } catch (const Error& e) {
    err << "systole: " << e.what() << '\n' << std::flush;
  }
  out << quantities::quantityTable(results, csv) << std::flush;
  return quantities::allPassed(results);
}

} // namespace systole::launcher
