#pragma once
// Numbers on the command line read strictly: the whole text must be the number, finite and in
// range, and an error says which of those it is not. CLI11's own checks let NaN through, read
// "-1" as the largest unsigned integer, and print DBL_MAX in full as a bound.

#include <CLI/CLI.hpp>

namespace faultbench::app {

// A duration in seconds: a finite number greater than 0.
CLI::Validator positive_seconds();
// A seed: an integer from 0 to 2^64 - 1, written in decimal digits.
CLI::Validator seed_number();

// A count: a whole number from 1 to 2^64 - 1, written in decimal digits.
CLI::Validator positive_count();

}  // namespace faultbench::app
