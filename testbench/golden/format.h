// ppconv — the fixed-point formats as golden-fixed reads them. Their names and widths are the
// model's description (modules/formats.h); what each step computes is specified in
// ARCHITECTURE.md "Fixed-point formats", and golden-fixed implements it with its own code
// (golden/dda.h, golden/kernel.h fixed_weights, golden/composite.h).
#pragma once
#include <string>

#include "modules/formats.h"

namespace ppconv {

// Checks the format.* ranges (throws InputError naming `file` and the field).
void validate_formats(const Formats& f, const std::string& file);

}  // namespace ppconv
