#include "stride/files/number_text.hpp"

#include <iomanip>
#include <locale>
#include <sstream>

namespace stride::files {

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string general(double value, int significant) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(significant) << value;
  return out.str();
}

}  // namespace stride::files
