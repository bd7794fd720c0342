// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_csv.h"

#include "choreoseg/cli_common.h"

namespace choreoseg::cli::batch {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string trim(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && is_blank(s[b])) ++b;
    while (e > b && is_blank(s[e - 1])) --e;
    return s.substr(b, e - b);
}

class CsvParser {
public:
    CsvParser(const std::string& text, const std::string& file) : text_(text), file_(file) {
        if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
    }

    std::vector<CsvRecord> parse() {
        std::vector<CsvRecord> records;
        while (pos_ < text_.size()) {
            CsvRecord rec;
            rec.line = line_;
            any_quoted_ = false;
            read_record(rec.fields);
            const bool blank = rec.fields.size() == 1 && rec.fields[0].empty() && !any_quoted_;
            if (!blank) records.push_back(std::move(rec));
        }
        return records;
    }

private:
    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
    }

    // Consumes one record and its line ending.
    void read_record(std::vector<std::string>& fields) {
        for (;;) {
            fields.push_back(read_field());
            if (pos_ >= text_.size()) return;
            const char c = text_[pos_];
            if (c == ',') {
                ++pos_;
                continue;
            }
            // read_field stops only at a comma, a line end or the end of text.
            if (c == '\r') ++pos_;
            if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
            ++line_;
            return;
        }
    }

    std::string read_field() {
        std::size_t p = pos_;
        while (p < text_.size() && is_blank(text_[p])) ++p;
        if (p < text_.size() && text_[p] == '"') {
            pos_ = p;
            any_quoted_ = true;
            return read_quoted();
        }
        std::string raw;
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == ',' || c == '\n' || c == '\r') break;
            if (c == '"') fail(line_, "stray quote inside an unquoted field (quote the whole field)");
            raw.push_back(c);
            ++pos_;
        }
        return trim(raw);
    }

    std::string read_quoted() {
        const std::size_t opened_on = line_;
        ++pos_;  // the opening quote
        std::string value;
        for (;;) {
            if (pos_ >= text_.size()) fail(opened_on, "unterminated quoted field");
            const char c = text_[pos_++];
            if (c == '"') {
                if (pos_ < text_.size() && text_[pos_] == '"') {
                    value.push_back('"');
                    ++pos_;
                    continue;
                }
                break;
            }
            if (c == '\n') ++line_;
            value.push_back(c);
        }
        while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
        if (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '\n' && text_[pos_] != '\r')
            fail(line_, "text after a closing quote");
        return value;
    }

    const std::string& text_;
    const std::string& file_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    bool any_quoted_ = false;  // in the current record; `""` alone is a field, not a blank line
};

}  // namespace

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& file) {
    return CsvParser(text, file).parse();
}

std::string csv_field(const std::string& value) {
    const bool needs_quotes = value.find_first_of(",\"\r\n") != std::string::npos ||
                              (!value.empty() && (is_blank(value.front()) || is_blank(value.back())));
    if (!needs_quotes) return value;
    std::string out = "\"";
    for (char c : value) {
        if (c == '"') out.push_back('"');
        out.push_back(c);
    }
    out.push_back('"');
    return out;
}

std::string csv_line(const std::vector<std::string>& fields) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i) out.push_back(',');
        out += csv_field(fields[i]);
    }
    out.push_back('\n');
    return out;
}

}  // namespace choreoseg::cli::batch
