#pragma once
// The one CSV writer: a header line of column names, then a line per row, cells separated by
// commas, an empty cell where there is no finite number. Used for a run's histories and tables
// (flutterlab run --out / --format csv) and for a stored result's (GET /v1/jobs/{id}/result with
// Accept: text/csv).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace flutterlab::server {

/// `rows` lines after the header; line `i` has `cells(i)` cells (at most the header's count: a
/// table's row may be shorter), and `cell(out, i, k)` appends cell k of line i (nothing for an
/// empty cell).
std::string csv_text(const std::vector<std::string>& header, std::size_t rows,
                     const std::function<std::size_t(std::size_t row)>& cells,
                     const std::function<void(std::string& out, std::size_t row, std::size_t column)>& cell);

}  // namespace flutterlab::server
