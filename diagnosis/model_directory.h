#pragma once
// Saving and loading a trained model directory (the layout of diagnosis/model_bundle.h), so the
// online diagnoser runs only on a model that is whole and was learnt on the features this build
// computes.

#include <string>

#include "diagnosis/model_bundle.h"

namespace faultbench::diagnosis {

// manifest.json's "format"; a directory of another version is refused.
inline constexpr int kModelFormatVersion = 3;

// Writes bundle into dir: manifest.json, models/ALGO.model for each classifier, and each
// ontology file copied into ontology/ under its own name. The files are written to
// dir + ".partial", which replaces dir only once everything is written, so a failed save leaves
// no half-written model. Throws base::InputError when dir exists and is not a model directory,
// when a classifier is untrained or missing the chosen algorithm, or a file cannot be written.
void save_model_bundle(const ModelBundle& bundle, const std::string& dir);

// Reads a directory written by save_model_bundle. Throws base::InputError naming the file and
// the reason when the manifest is missing or corrupt, of another format version, a listed file
// is missing or its SHA-256 differs, a model does not load, or the manifest's fingerprint is not
// what this build computes for its feature set and parameters (a model of other features).
ModelBundle load_model_bundle(const std::string& dir);

// The model's fingerprint: the SHA-256 of dir/manifest.json, which lists every model file's
// SHA-256. Throws base::InputError naming the file when it cannot be read.
std::string model_fingerprint(const std::string& dir);

}  // namespace faultbench::diagnosis
