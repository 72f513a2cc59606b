// Checks of numeric option values with our own messages ("must be > 0, got
// -0.1"), in place of CLI11's (which print the type's whole range).
#ifndef AMLOC_CLI_VALIDATORS_H_
#define AMLOC_CLI_VALIDATORS_H_

#include <CLI/CLI.hpp>

namespace amloc::cli {

// Accepts a finite number > 0.
CLI::Validator Positive();
// Accepts a finite number ≥ 0.
CLI::Validator NonNegative();
// Accepts a finite number in [low, high].
CLI::Validator InRange(double low, double high);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_VALIDATORS_H_
