// SPDX-License-Identifier: GPL-3.0-or-later
// The manifest: a CSV with a header naming the columns of each item.
//   required: id, audio, and mocap (unless the batch is --beats-only)
//   optional: offset_s, bpm, check_bpm, meter, truth
// Paths are relative to the manifest's directory. An unknown column is an error, so a
// misspelt "chek_bpm" cannot silently turn a check off.
#pragma once

#include <string>
#include <vector>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

enum class BatchMode { Segment, BeatsOnly };

// Items in row order (index = row position). Files are not opened here: a missing or
// corrupt file fails its own item at run time, not the whole batch. Throws InputError
// "MANIFEST:LINE: problem" for malformed CSV, unknown/duplicate/missing columns, a row
// with the wrong number of fields, an empty or unsafe or duplicate id, an empty required
// path, or a number that does not parse.
std::vector<BatchItem> parse_manifest(const std::string& text, const std::string& manifest_path,
                                      BatchMode mode);

// Reads the file and parses it; an unreadable or empty file is an InputError.
std::vector<BatchItem> read_manifest(const std::string& manifest_path, BatchMode mode);

// Throws InputError(where + ": " + problem) unless `id` can name a file in the output
// directory: non-empty, no path separator, not starting with '.', no control characters.
void check_item_id(const std::string& id, const std::string& where);

}  // namespace choreoseg::cli::batch
