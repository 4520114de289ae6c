#pragma once
// drpack's contact laws in LAMMPS's words (pair granular and the wall/gran fixes), shared by the
// LAMMPS engine and the LAMMPS deck. Plain text: nothing here needs liblammps.
#include <string>

#include "drpack/physics/contact_params.hpp"

namespace drpack {

// LAMMPS's Tsuji damping: the damping coefficient is alpha(e) sqrt(m_eff k_n), a polynomial in the
// restitution input e (LAMMPS pair granular docs). drpack's ratio beta gives alpha = 2 beta, so the
// input is the e with alpha(e) = 2 beta; alpha falls from 1.2728 at e = 0 to 0.0003 at e = 1, so
// beta must lie in [0, 0.6364] (below 0.00015 it gets e = 1). Throws InputError(field) outside it.
double tsuji_alpha(double restitution);
double tsuji_restitution_for_damping_ratio(double beta, const char* field = "deck");

// "granular hooke kn e tangential linear_history kt x_t mu damping tsuji": the tangential damping
// is x_t times the normal one, so x_t = beta_s sqrt(k_s) / (beta_n sqrt(k_n)) (PEERS.md). It writes
// the linear law; a caller refuses the others.
std::string lammps_granular_law(const ContactParams& p, const char* field = "deck");
// The same words after "granular", as pair_coeff takes them.
std::string lammps_pair_coeff(const ContactParams& p, const char* field = "deck");

}  // namespace drpack
