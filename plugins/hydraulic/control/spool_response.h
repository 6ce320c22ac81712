// The servo-valve spool of the datasheet (docs/dob-ancc-plus.md eq. S1):
//   ẍ_v = ω_v² (u − x_v) − 2 ζ_v ω_v ẋ_v
// in closed form for any ζ_v > 0: its step response, and one exact zero-order-hold step of the
// state. Used by the spool step of dob_ancc_plus (SpoolCompensator) and by the fault supervisor,
// which compares the spool position the measured flows imply with the position this model
// gives for the command (docs/faults.md §3).
#pragma once

namespace ahcsim {

// Step response of the spool from rest to u = 1 after time t_s: position and velocity, for
// under-, critically and over-damped spools.
void SpoolStepResponse(double omega_rad_per_s, double zeta, double t_s, double* x, double* v_per_s);

// Advances the spool state (x, v) over dt_s with the command u held (exact ZOH):
//   (x, v)(dt) = (u, 0) + e^{A dt} (x − u, v),
// where e^{A dt}'s columns are the free responses from (1, 0) and (0, 1), both from the step
// response (x_s, v_s) at dt: (1 − x_s, −v_s) and (v_s/ω², 1 − x_s − 2ζ v_s/ω).
void AdvanceSpool(double omega_rad_per_s, double zeta, double u, double dt_s, double* x,
                  double* v_per_s);

}  // namespace ahcsim
