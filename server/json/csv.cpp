#include "server/json/csv.hpp"

namespace flutterlab::server {

std::string csv_text(const std::vector<std::string>& header, std::size_t rows,
                     const std::function<std::size_t(std::size_t row)>& cells,
                     const std::function<void(std::string& out, std::size_t row, std::size_t column)>& cell) {
  std::string out;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (k) out += ',';
    out += header[k];
  }
  out += '\n';
  for (std::size_t i = 0; i < rows; ++i) {
    const std::size_t n = cells(i);
    for (std::size_t k = 0; k < n; ++k) {
      if (k) out += ',';
      cell(out, i, k);
    }
    out += '\n';
  }
  return out;
}

}  // namespace flutterlab::server
