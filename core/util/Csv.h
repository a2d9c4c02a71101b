#pragma once
// CSV text of every output file (RFC 4180): fields separated by commas, rows ended by LF, a field
// quoted only when it holds a comma, a double quote, CR or LF (a double quote inside is doubled),
// numbers in the shortest representation that reads back exactly.

#include <charconv>
#include <concepts>
#include <initializer_list>
#include <string>
#include <string_view>

namespace catenary {

inline void appendNumber(std::string& out, double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
}

// Appends `text` to `out` as one CSV field, quoted when it needs to be.
void appendCsvField(std::string& out, std::string_view text);

// Builds a CSV text row by row: field(...) adds a field to the current row, endRow() ends it.
class CsvWriter {
public:
    CsvWriter() = default;
    explicit CsvWriter(std::initializer_list<std::string_view> header); // the header row

    CsvWriter& field(std::string_view text);
    CsvWriter& field(const char* text) { return field(std::string_view(text)); }
    CsvWriter& field(const std::string& text) { return field(std::string_view(text)); }
    CsvWriter& field(double v); // shortest round-trip representation (nan, inf as to_chars writes them)
    template <std::integral T> CsvWriter& field(T v) { return field(std::string_view(std::to_string(v))); }
    CsvWriter& emptyField() { return field(std::string_view()); }
    // A field already formatted by the caller (a number with a fixed precision): written as is.
    CsvWriter& rawField(std::string_view text);
    CsvWriter& row(std::initializer_list<std::string_view> fields);
    CsvWriter& endRow();

    const std::string& text() const { return m_text; }
    std::string take() { return std::move(m_text); }

private:
    void separate();

    std::string m_text;
    std::size_t m_fields = 0; // fields in the current row
    bool m_lastEmpty = false; // the only field so far is empty (written as "" at the row's end)
};

} // namespace catenary
