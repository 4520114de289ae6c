#pragma once
// Ready-to-run decks: a specimen and an input script for the code a researcher takes it into next
// (LAMMPS, LIGGGHTS, YADE, PFC3D). The script rebuilds what drpack knows of the specimen: the box,
// the platen at the stress the specimen carries, the material and the contact law mapped to the
// other code's own (as ../shared/reference/PEERS.md measured), units stated, and then runs a short
// hold so that the user sees it stay put before adding the next step. Each writer lives in its own
// file (deck_lammps.cpp, ...); this header is what the CLI and the pipeline use.
#include <optional>
#include <string>

#include "drpack/engine/own_engine.hpp"
#include "drpack/io/exports.hpp"
#include "drpack/physics/contact_params.hpp"

namespace drpack {

struct DeckPlaten {
  double height = 0.0;  // m: the platen's plane
  double stress = 0.0;  // Pa: the normal stress the specimen puts on it (held as a dead load)
};

struct Deck {
  SpecimenData specimen;  // positions, radii, velocities, density and the box
  ContactParams particle, wall;
  double gravity = 9.81;  // m/s2, along -z
  double time_step = 1.0e-6;
  std::optional<DeckPlaten> platen;  // none: the top is open
  int hold_steps = 5000;             // the short hold each script runs
  std::string source;                // where the specimen came from, for the scripts' headers
};

enum class DeckFormat { lammps, liggghts, yade, pfc };

// "lammps-deck", "liggghts-deck", "yade-script", "pfc"; nullopt for a plain export format.
std::optional<DeckFormat> parse_deck_format(const std::string& name);
const char* deck_format_name(DeckFormat f);

// The deck of a drpack state: the box, the platen (the wall
// named "platen") at the stress its contacts carry now, the laws and the time step of the state. `source`
// names it in the scripts.
Deck deck_of_state(const SpecimenState& state, const Container& box, double density,
                   const std::string& source);

// Why a deck of this format cannot be written for this state, or empty: the decks map the linear
// law only, so far (Hertz-Mindlin and rolling resistance are drpack's own options), rebuild boxes,
// and cylindrical moulds and periodic cells in LAMMPS and LIGGGHTS.
std::string deck_unsupported(const Deck& deck, DeckFormat format);

// Writes the specimen and the script into `dir` (created if missing; files replaced atomically).
// Returns the script's path. Throws InputError("deck") for a law the target code cannot express.
std::string write_deck(const std::string& dir, const Deck& deck, DeckFormat format);

}  // namespace drpack
