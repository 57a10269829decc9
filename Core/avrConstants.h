// SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Constants of the integration model, shared by the C++ core and the GLSL integrator.
// Only #define lines and // comments: C++ includes this file and the shader build pastes it
// into the fragment shader, so both read the same numbers.
#ifndef avrConstants_h
#define avrConstants_h

// Opacity is clamped below 1 so that tau = -ln(1 - alpha) / u stays finite; an alpha = 1 band
// then absorbs all but a 1e-6 fraction of the light per unit distance.
#define AVR_ALPHA_MAX 0.999

// Rays stop when the transmittance falls below this fraction of the tolerance: what is left
// behind can change no channel by more than that. Over bricks composited in depth order it
// holds too: a brick that stops leaves at most its transmittance, the bricks behind it are
// scaled by that, so n bricks leave less than fraction * tolerance / (1 - fraction * tolerance).
#define AVR_TERMINATION_FRACTION 0.25

// Budget control: of the tolerance (less what early termination leaves), the share the
// estimates may spend. Measured on 12,000 random scenes at epsilon 0.01 to 0.001: at 1 with
// each step's own estimate alone, 10 scenes missed epsilon = 0.001, by up to 2.7 times (at
// 0.5, 2); with the window across each step's start estimated too (avrBudget.cxx), none did,
// and the benchmark's MRI heads, which missed at 1 before the guard, keep epsilon.
#define AVR_BUDGET_SAFETY 1.0

// Budget control: the share of the budget earned in proportion to the length travelled; the
// rest is earned in proportion to the opacity gathered, so that the steps which make the
// image may spend what empty and transparent stretches leave.
#define AVR_LENGTH_SHARE 0.5

// Budget control: step estimates are signed, and errors of opposite signs cancel along a ray
// as the rule's errors do; this share of their magnitudes is spent too, for an estimate is not
// exact. Measured: at 0.25, 0.24% of an MRI head's rays exceeded epsilon = 0.001.
#define AVR_MAGNITUDE_SHARE 0.5

// Budget control: two segments against one estimate this many times the error of the two
// (the pre-integrated segment rule is second order in the step).
#define AVR_SEGMENT_RICHARDSON 3.0

// Budget control: a step with a segment of more optical depth than this is halved. Light from
// such a segment comes from its front, whose colour the line between its samples decides and
// the estimate (two lines against one over the whole step) does not check. Measured on the
// same 12,000 scenes: without it, three rays entering an alpha = 1 band in one step missed
// epsilon = 0.001 by up to 2 times; at 2, none did. Once the chord's bound (avrBudget.cxx)
// let steps near sharp knots grow, steps into opaque bands whose s curved, where attenuation
// weights the front and the estimate saw an eighth to a fifth of the error, missed by 1.05
// times at 2 (a held-out scene: segments of 1.9 optical depths) and by 1.1 times at 1 (a scene
// held out further: 0.8); at 0.5, none of 28,000 scenes misses for it, for 7% more
// evaluations on the alpha = 1 band and 4% on Marschner-Lobb.
#define AVR_MAX_SEGMENT_DEPTH 0.5

// Budget control: s runs one way over a step where its runs over the two halves add up to at
// least this fraction of the longer: the whole step's means then follow from the halves'.
#define AVR_ONE_WAY 0.1

// Budget control: how far s is taken to stray unseen past a colour knot, as a share of how far
// it is taken to stray past an onset knot (the samples' differences). Measured on 12,000
// random scenes (epsilon 0.01 to 0.001): before colour knots were counted (and before
// AVR_MAX_SEGMENT_DEPTH), 20 scenes missed epsilon, by up to 4.5 times; at 0.5, 2 (by up to
// 1.46 times, at kinks of s, not colour), with 9-18% more evaluations on the MRI heads' smooth
// preset and none more on the other benchmark scenes.
#define AVR_COLOR_REACH 0.5

// Budget control: two samples that straddle a sharp knot are charged what their segment may be
// off by (avrBudget.cxx: straddleTau) where their scalar run holds at most this many pieces
// of the transfer functions past the first (the colour's range over the run is sought piece by
// piece); across more the step is shortened. Measured: at 2 the benchmark's sharp scenes took
// 2% more evaluations (ch2betterBand 10%); at 32 the same as at 8.
#define AVR_STRADDLE_PIECES 8

// Budget control: after a step, the next one doubles where what was unspent before it is this
// many times what it spent.
#define AVR_GROWTH_MARGIN 4.0

// Paper control: Richardson factor of Simpson's rule, D - S estimates 15 times the error of D.
#define AVR_RICHARDSON 15.0

// Paper control: which of a Simpson step's five nodes are known (bit i: node i), as they are
// reused: all of them, those of the left half after a halving (0, 2, 4), and the start.
#define AVR_ALL_NODES 31
#define AVR_SIMPSON_NODES 21
#define AVR_FIRST_NODE 1

// Budget control: a step at h_min that still fails its error test or the guard is halved
// further, down to h_min / this at most, where it is accepted; below the tolerance
// AVR_FLOOR_TOLERANCE that floor shrinks with the square root of the tolerance, as the
// error of the rule's steps grows with the square of their length.
#define AVR_BELOW_MIN_STEP 64.0
#define AVR_FLOOR_TOLERANCE 0.005

// Budget control: a step within this share of h_min, or of the floor, counts as on it (the
// halvings land on either exactly). A share of the step, not of the ray's length, so that the
// CPU and the GPU, whose round-off margins for the ray's length differ a thousandfold, judge
// the same steps alike. Measured: with the GPU's margin (1e-6 of the ray's length) in its
// place, the GPU passed untested the steps just above the floor that the CPU tests, and took
// 3.3% fewer evaluations than the CPU on the head's thin band at epsilon = 0.001 (4% on the
// benchmark's); the CPU path's steps are the same with either.
#define AVR_STEP_SLACK 1e-3

// Budget control: the longest distance between samples, in cells of the axis a ray crosses
// fastest. Measured: at 3 (steps of 6 voxels on a grid of spacing 0.5 x 1 x 2), 1.3% of the
// rays through Marschner-Lobb missed a faint layer by up to 0.013 at epsilon = 0.005.
#define AVR_SAMPLE_CELLS 1.5

// Pre-integration: below this |q| the closed forms of a piece's integrals cancel (in float
// from 0.2 down), and their Taylor series, to q^12, are used instead.
#define AVR_SERIES_BELOW 0.2

// Pre-integration: a run within one piece (a segment's, or across knots the rest of its lower
// end's piece) below this fraction of its ends' offsets into the piece takes the trapezoid
// rule in s, corrected by its leading error term (TransferFunction::SegmentMeans), where the
// difference of the integrals would lose the digits it is divided by (in float, 6e-8 / 1e-2
// relative at most). The C++ takes the same fraction, so that both paths judge the same
// steps alike. Measured: at 1e-3, GL and CPU took
// the same steps on 92% of Marschner-Lobb's rays, at 1e-2 on 97%.
#define AVR_MEANS_FALLBACK 1e-2

// Budget control: the mean over a chord of how far s may lie from it, as a share of the bound
// on its peak (avr::Volume::LineDeviation): s - chord is the integral of s'' against a kernel
// that vanishes at the ends, whose mean is 2/3 of its peak for the bend within cells (a
// parabola's) and 1/2 for a kink at a face (a tent's).
#define AVR_BEND_MEAN (2.0 / 3.0)
#define AVR_KINK_MEAN 0.5

// Edge length, in cells, of a block of the min-max grid (empty-space skipping and the guard).
#define AVR_BLOCK_CELLS 4

// What a block of the min-max grid holds for the budget control: nothing (the opacity is zero
// over its scalar range: skipped), or a sharp knot of the transfer functions within that range
// (the guard reads its slope bound); else neither. Ordered so that the union of blocks is the
// largest.
#define AVR_BLOCK_PLAIN 0
#define AVR_BLOCK_EMPTY 1
#define AVR_BLOCK_SHARP 2

// Budget control: a transfer-function piece is sharp where tau can change by more than this
// optical depth per voxel over one voxel of travel at the field's steepest slope. Measured:
// the MRI head preset on ch2 reaches 0.75 of it, the opacity spike 1,000 times it.
#define AVR_SHARP_DEPTH_CHANGE 1.0

// Budget control: a piece is sharp too where its colour can change by more than this over one
// voxel of travel at the field's steepest slope, times what a voxel of it absorbs: a colour
// edge that thick steps cross. Measured: the benchmark's presets reach 0.19 of it, a random
// scene whose colour steps by 0.7 over 0.3% of the range 37 times it (which missed epsilon).
#define AVR_SHARP_COLOR_CHANGE 1.0

#endif
