#pragma once
// The case file's rules that span several keys, or the content of a list: what the method needs
// of the values together, checked before any work (docs/config.md lists them). Each refusal is an
// InputError whose field names every key involved, comma-separated.
#include "drpack/io/case_config.hpp"

namespace drpack {

// About how many spheres the placement will make: the container's solid volume at the placement
// porosity over the grading's mean sphere volume (sampled with a fixed seed).
double expected_sphere_count(const CaseConfig& c);

// A vibrating floor means the lab's table only under fixed side walls: in a laterally periodic
// cell the whole column moves with the floor. Throws InputError for a periodic container, naming
// `asked_by`, the key that asks for the table.
void check_vibration_container(const CaseConfig& c, const char* asked_by = "vibration");

// Throws InputError for the first rule the case breaks.
void check_case_rules(const CaseConfig& c);

}  // namespace drpack
