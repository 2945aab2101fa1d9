#pragma once
// gnuplot for the figures of `meniscus report` and `meniscus study accuracy`: the one way a
// script is run and the one way text goes into a script's double-quoted strings.
#include <filesystem>
#include <string>

namespace meniscus::cli {

// TEXT safe inside a double-quoted gnuplot string: quotes, CR and LF become ', commas ;.
std::string gnuplot_text(std::string text);

// Runs PROGRAM SCRIPT without a shell, so that no path is misread. Throws std::runtime_error when
// the program cannot start or exits with a failure.
void run_gnuplot(const std::filesystem::path& script, const std::string& program = "gnuplot");

}  // namespace meniscus::cli
