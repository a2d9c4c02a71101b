#include "util/Csv.h"

namespace catenary {

void appendCsvField(std::string& out, std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
        out += text;
        return;
    }
    out += '"';
    for (char c : text) {
        out += c;
        if (c == '"') {
            out += '"';
        }
    }
    out += '"';
}

CsvWriter::CsvWriter(std::initializer_list<std::string_view> header) {
    row(header);
}

void CsvWriter::separate() {
    if (m_fields > 0) {
        m_text += ',';
    }
    ++m_fields;
}

CsvWriter& CsvWriter::field(std::string_view text) {
    separate();
    m_lastEmpty = m_fields == 1 && text.empty();
    appendCsvField(m_text, text);
    return *this;
}

CsvWriter& CsvWriter::field(double v) {
    separate();
    m_lastEmpty = false;
    appendNumber(m_text, v);
    return *this;
}

CsvWriter& CsvWriter::rawField(std::string_view text) {
    separate();
    m_lastEmpty = m_fields == 1 && text.empty();
    m_text += text;
    return *this;
}

CsvWriter& CsvWriter::row(std::initializer_list<std::string_view> fields) {
    for (std::string_view f : fields) {
        field(f);
    }
    return endRow();
}

CsvWriter& CsvWriter::endRow() {
    if (m_fields == 1 && m_lastEmpty) {
        m_text += "\"\""; // a row of one empty field, not a blank line (which readers skip)
    }
    m_text += '\n';
    m_fields = 0;
    m_lastEmpty = false;
    return *this;
}

} // namespace catenary
