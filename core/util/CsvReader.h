#pragma once
// Reading of the CSV files of the output contract (RFC 4180, util/Csv.h): quoted fields with
// doubled quotes, commas and line breaks inside quotes, rows ended by LF or CRLF.

#include <string>
#include <string_view>
#include <vector>

namespace catenary {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows; // each row has header.size() fields

    // Index of the column named `name`, -1 when there is none.
    int column(std::string_view name) const;
};

// Parses `text`; throws IoError naming `fileName` and the line for an unterminated quote or a
// row whose number of fields differs from the header's (a truncated file).
CsvTable parseCsv(std::string_view text, const std::string& fileName);

// The number in a field; NaN for an empty field. Throws IoError naming the file, line and
// column for anything else.
double csvNumber(const std::string& field, const std::string& fileName, std::size_t row, std::string_view column);

} // namespace catenary
