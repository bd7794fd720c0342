// SPDX-License-Identifier: GPL-3.0-or-later
// CSV as RFC 4180 writes it: comma-separated, fields optionally in double quotes, a quote
// inside quotes doubled, line breaks allowed inside quotes. Spaces around an unquoted
// field are trimmed (people write "id, mocap, audio").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace choreoseg::cli::batch {

struct CsvRecord {
    std::size_t line = 0;  // 1-based line on which the record starts
    std::vector<std::string> fields;
};

// Parses `text`; blank lines are skipped, a UTF-8 byte-order mark and CRLF endings are
// accepted. Throws InputError "FILE:LINE: problem" for an unterminated quote or text
// after a closing quote.
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& file);

// One field, quoted when it holds a comma, quote, line break or edge space.
std::string csv_field(const std::string& value);

// A record terminated by "\n".
std::string csv_line(const std::vector<std::string>& fields);

}  // namespace choreoseg::cli::batch
