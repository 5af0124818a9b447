// airfoil_fuzz — libFuzzer target for the airfoil-table readers (framework/src/airfoil): the input
// is read as `table.c81` (always the C81 reader) and as `table.csv` (the CSV reader, or C81 when
// the first line is not a CSV header), exactly as a case's `airfoil:` file is read. A table that
// is accepted is also sampled, as a blade element samples it.
#include <rotorlab/airfoil.hpp>

#include "fuzz_support.hpp"

using namespace rotorlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::read_as({"table.c81", "table.csv"}, data, size, [](const std::string& path) {
    const AirfoilTable t = AirfoilTable::read(path);
    double sum = 0.0;
    for (double a = -4.0; a <= 4.0; a += 0.37)
      for (double m : {0.0, 0.3, 0.7, 1.2}) {
        const AirfoilCoefficients c = t.at(a, m);
        sum += c.cl + c.cd + c.cm + t.lift_slope(a, m);
      }
    volatile double sink = sum;  // keeps the lookups
    (void)sink;
  });
  return 0;
}
