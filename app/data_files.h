#pragma once
// Where the command line finds the data faultbench ships (scenarios/, robots/, kb/ontologies/,
// ml/data/): beside an installed binary (PREFIX/share/faultbench), or the source tree a build
// tree's binary was built from, so that defaults and the shipped files' names work from any
// directory.

#include <CLI/CLI.hpp>
#include <string>

namespace faultbench::app {

// $FAULTBENCH_DATA_DIR when set; else PREFIX/share/faultbench when the running binary is
// PREFIX/bin/faultbench and that folder exists (an installed faultbench); else the source tree.
std::string data_dir();

// A file a user names: as written when it exists (relative to the current directory) or is
// absolute; else the shipped file of that name under data_dir() when there is one; else as
// written, for the error to name.
std::string data_path(const std::string& path);

// CLI11's ExistingFile for a file argument, after data_path: `faultbench run
// scenarios/baseline_jackal.yaml` works from any directory.
CLI::Validator existing_data_file();

}  // namespace faultbench::app
