#pragma once
// The antialiasing options of `hillray render`: their flags and help text, built from the
// method table (render/antialiasing/antialiasing.hpp), so a method appears in them by its row
// alone. main.cpp binds them straight into AntialiasingSettings (CLI11 stays in main.cpp).

#include "render/antialiasing/antialiasing.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli {

// The flag of each option: "--samples", "--threshold", "--depth", "--seed", "--filter".
std::string antialiasingFlag(AntialiasingOption option);

// The names --aa accepts, in the table's order.
std::vector<std::string> antialiasingMethodNames();

// --aa's help: "antialiasing method: none (one ray per pixel), grid (regular), ...".
std::string antialiasingMethodHelp();

// An option's help: the methods it applies to, grouped by what it means to them, in the table's
// order ("grid, jitter: samples per axis (n x n per pixel); random: samples per pixel"); the
// threshold's says each group's default, the filter's adds the filters and their default radii.
std::string antialiasingOptionHelp(AntialiasingOption option);

// Refuses (UsageError, exit status 2) an option given that the method does not use, naming the
// methods it applies to: "--samples does not apply to --aa none (it applies to grid, jitter,
// random)". The method table says which apply (AntialiasingMethodInfo::uses).
void checkAntialiasingOptionsApply(AntialiasingMethod method,
                                   const std::vector<AntialiasingOption>& given);

}  // namespace hillray::cli
