#include "util/CsvReader.h"

#include "io/ModelError.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace catenary {

int CsvTable::column(std::string_view name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

namespace {

// Reads one row starting at `pos`; false at the end of the text.
bool readRow(std::string_view text, std::size_t& pos, std::vector<std::string>& fields, std::size_t& line,
             const std::string& fileName) {
    fields.clear();
    if (pos >= text.size()) {
        return false;
    }
    std::string field;
    const std::size_t startLine = line;
    while (true) {
        if (pos < text.size() && text[pos] == '"') {
            ++pos;
            while (true) {
                if (pos >= text.size()) {
                    throw IoError(fileName + ": line " + std::to_string(startLine) +
                                  ": a quoted field is not closed (the file is truncated)");
                }
                const char c = text[pos++];
                if (c == '"') {
                    if (pos < text.size() && text[pos] == '"') {
                        field += '"';
                        ++pos;
                        continue;
                    }
                    break;
                }
                line += c == '\n' ? 1 : 0;
                field += c;
            }
        }
        while (pos < text.size() && text[pos] != ',' && text[pos] != '\n' && text[pos] != '\r') {
            field += text[pos++];
        }
        fields.push_back(std::move(field));
        field.clear();
        if (pos >= text.size()) {
            return true;
        }
        const char c = text[pos++];
        if (c == ',') {
            continue;
        }
        if (c == '\r' && pos < text.size() && text[pos] == '\n') {
            ++pos;
        }
        ++line;
        return true;
    }
}

} // namespace

CsvTable parseCsv(std::string_view text, const std::string& fileName) {
    CsvTable table;
    // a UTF-8 byte-order mark (spreadsheets write one) is no part of the first column's name
    std::size_t pos = text.starts_with("\xEF\xBB\xBF") ? 3 : 0, line = 1;
    if (!readRow(text, pos, table.header, line, fileName)) {
        throw IoError(fileName + ": the file is empty (no header row)");
    }
    std::vector<std::string> fields;
    while (true) {
        const std::size_t rowLine = line;
        if (!readRow(text, pos, fields, line, fileName)) {
            break;
        }
        if (fields.size() != table.header.size()) {
            throw IoError(fileName + ": line " + std::to_string(rowLine) + " has " + std::to_string(fields.size()) +
                          " fields, the header " + std::to_string(table.header.size()) +
                          (pos >= text.size() ? " (the file is truncated)" : ""));
        }
        table.rows.push_back(fields);
    }
    if (!text.empty() && text.back() != '\n') {
        throw IoError(fileName + ": the last row does not end with a line feed (the file is truncated)");
    }
    return table;
}

double csvNumber(const std::string& field, const std::string& fileName, std::size_t row, std::string_view column) {
    if (field.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    double v = 0.0;
    const auto res = std::from_chars(field.data(), field.data() + field.size(), v);
    if (res.ec != std::errc() || res.ptr != field.data() + field.size()) {
        throw IoError(fileName + ": row " + std::to_string(row + 1) + ", column " + std::string(column) +
                      ": '" + field + "' is not a number");
    }
    return v;
}

} // namespace catenary
