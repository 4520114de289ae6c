#pragma once
// drpack's own binary file: a whole specimen (particles, walls, laws, clock, contact history) plus
// the state of the stage that was running. It is both the checkpoint of a long stage and the
// result of a finished one; loading it continues bitwise where it stopped. Wall motions are not
// stored: the stage that resumes attaches them again.
// The file ends with a checksum (FNV-1a 64) of all before it: a damaged, truncated or older file
// is refused with InputError (naming the file), never read as other numbers. The same state always
// gives the same bytes (no struct padding is written).
#include <string>

#include "drpack/engine/specimen_state.hpp"
#include "drpack/protocol/stage.hpp"

namespace drpack {

struct Checkpoint {
  std::string stage;          // which stage wrote it ("deposit", "compact mu=0.05", ...)
  std::string inputs_hash;    // of the inputs that produced it (reuse only when equal)
  bool finished = false;      // the stage ended; otherwise a mid-stage checkpoint
  double wall_seconds = 0.0;  // spent on the stage so far, over every session
  SpecimenState specimen;     // its contact history as the stage's engine handed it back
  StageState stage_state;
};

// The same, by reference: what a stage's checkpoint writes without copying its specimen (a copy
// would double the memory a large bed's checkpoint needs).
struct CheckpointView {
  const std::string& stage;
  const std::string& inputs_hash;
  bool finished;
  double wall_seconds;
  const SpecimenState& specimen;
  const StageState& stage_state;
};

void write_checkpoint(const std::string& path, const CheckpointView& c);
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);
// The same bytes in memory, for a state sent to another process; `source` names it in errors.
std::string checkpoint_bytes(const Checkpoint& c);
Checkpoint checkpoint_of_bytes(const std::string& bytes, const std::string& source);

}  // namespace drpack
