// Constants of the integration model, shared by the C++ core and the GLSL integrator.
// Only #define lines and // comments: C++ includes this file and the shader build pastes it
// into the fragment shader, so both read the same numbers.
#ifndef avrConstants_h
#define avrConstants_h

// Opacity is clamped below 1 so that tau = -ln(1 - alpha) / u stays finite; an alpha = 1 band
// then absorbs all but a 1e-6 fraction of the light per unit distance.
#define AVR_ALPHA_MAX 0.999

// Rays stop when the transmittance falls below this fraction of the tolerance: what is left
// behind can change no channel by more than that.
#define AVR_TERMINATION_FRACTION 0.25

// Budget control: the estimate |D - S| / 15 assumes a smooth integrand; the kinks trilinear
// interpolation puts at every cell face make it low (by up to about 5 times for a step across
// one), so only this fraction of the tolerance is spent on estimates. Measured: at 1 the error
// on Marschner-Lobb with anisotropic spacing reached 1.3 epsilon at epsilon = 1e-4.
#define AVR_BUDGET_SAFETY 0.5

// Budget control: of the per-step allowance, this share goes to the inner integral (tau, which
// drives alpha and the transmittance), the rest to the outer (colour) integral.
#define AVR_INNER_SHARE 0.5

// Richardson factor of Simpson's rule: D - S estimates 15 times the error of D.
#define AVR_RICHARDSON 15.0

// Budget control: a step is cut where its samples show s crossing a transfer-function
// breakpoint, so that kinks fall on step ends. A crossing within this fraction of the step
// from either end counts as on it.
#define AVR_CROSSING_SNAP 0.001

// Budget control: a step at h_min that still fails its error test or the guard is halved
// further, down to h_min / this at most, where it is accepted.
#define AVR_BELOW_MIN_STEP 64.0

// Edge length, in cells, of a block of the min-max grid (empty-space skipping and the guard).
#define AVR_BLOCK_CELLS 4

#endif
