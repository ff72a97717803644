#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "controller/sample_table.h"

namespace wmr {

/// What a file of samples must hold: a parameter of kind kSampleFile declares it
/// (sim/scenario/schema.h).
struct SampleFileLayout {
  std::vector<std::string> columns{};           // the header's first names, in order
  std::vector<std::string> optional_columns{};  // names that may follow them, in order
  std::size_t min_rows{1};                      // fewest rows of samples
};

/// Reads a CSV file of samples of a function of its first column. Lines that are
/// empty or start with '#' are skipped; the first other line is the header, exactly
/// `layout.columns` joined by commas, optionally followed by the first few of
/// `layout.optional_columns`; every later line is one sample, a finite number per
/// header column (spaces around a value are allowed); there must be at least
/// `layout.min_rows` of them, and the first column must increase strictly from one to
/// the next. Throws InputError "FILE:LINE: what is wrong (got X)", FILE as `file`
/// names it and LINE the line at fault (the header's for too few rows), or
/// read_text_file's error when the file cannot be read.
std::shared_ptr<const SampleTable> read_sample_file(const std::filesystem::path& file,
                                                    const SampleFileLayout& layout);

/// "t,x,y or t,x,y,theta": the headers a layout accepts.
std::string accepted_headers(const SampleFileLayout& layout);

}  // namespace wmr
