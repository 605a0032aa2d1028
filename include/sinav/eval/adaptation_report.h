// The adaptation benchmark's outputs (eval/adaptation.h): `sinav eval --adaptation`'s text table
// and JSON, the JSON read back (reproduce, the sweep report), and the per-sample CSV.
#pragma once

#include <iosfwd>
#include <string>

#include "sinav/eval/adaptation.h"

namespace sinav {

std::string adaptation_json(const AdaptationResult& result);
// Reads adaptation_json's text back. Throws std::invalid_argument naming `source` when it is not
// such an object.
AdaptationResult adaptation_from_json(const std::string& text, const std::string& source);

// One row per family: measure, samples, slope, r2, the mean clearance and entries per grid value.
void print_adaptation_table(std::ostream& out, const AdaptationResult& result);

// One row per sample: family, r_prox, clearance, entries.
void write_adaptation_csv(const std::string& path, const AdaptationResult& result);

}  // namespace sinav
