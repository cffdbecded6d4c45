/*
 * relcheck deployed controller (generated; do not edit)
 * Design: DC-DC boost converter (SCOTS v0.2 examples/dcdc) over a lossy measurement channel: output feedback with a symbolic observer
 * Reference: SCOTS v0.2 examples/dcdc/dcdc.cc; Mizoguchi & Ushio 2016, Sec. 6 (the channel)
 * Design SHA-256 (embedded): d44c87d891b2321e5f550215c9f50fe803765361d0a72fb4ebfc29a826f64360
 * Verdict: certified; ctrl.nonblocking.deployed: holds; thm4.deployed: holds
 *
 * 27 states, 2 distinct plant inputs, 54 transitions;
 * tables 362 bytes (const), state 1 byte(s).
 *
 * Measurements: pass y as integer levels k with y = DELTA * k, DELTA = 1 (the level is the measured value).
 * In mode(s) 01 the sensor gives the constant y = (0), e.g. a lost packet:
 * pass the level(s) (0), as the plant's output rule says; the controller
 * cannot tell it from a measured value with the same level, and the certificate covers both.
 * See docs/deployment.md of relcheck for the API and the certificate.
 */
#ifndef RELCHECK_CONTROLLER_H
#define RELCHECK_CONTROLLER_H

#include <stdint.h>

#define RELCHECK_CERTIFIED 1
#define RELCHECK_N_STATES 27
#define RELCHECK_N_INPUTS 2     /* distinct plant inputs */
#define RELCHECK_INPUT_DIM 1     /* components of a plant input u */
#define RELCHECK_MEAS_DIM 1      /* components of a measurement y */
#define RELCHECK_UNKNOWN (-1)      /* no transition on this measurement: the state is kept */

typedef int32_t relcheck_level_t;     /* a measurement level k: y = DELTA * k */
typedef struct { uint8_t q; } relcheck_state_t;

/* An exact rational num/den (den > 0). */
typedef struct { int64_t num; int64_t den; } relcheck_rational_t;

/* The plant inputs: relcheck_inputs[i] is the u applied when a call returns i. */
extern const relcheck_rational_t relcheck_inputs[RELCHECK_N_INPUTS][RELCHECK_INPUT_DIM];

/* Start from the first measurement y0 (its levels): sets *state and returns the index
 * of the plant input to apply now, or RELCHECK_UNKNOWN (no initial state for y0). */
int relcheck_init(relcheck_state_t *state, const relcheck_level_t y0[RELCHECK_MEAS_DIM]);

/* One step: after applying the last input, measure y and call u = relcheck_step(&state, y);
 * returns the index of the plant input to apply now, or RELCHECK_UNKNOWN when the
 * controller has no transition on y (the state is kept; the certificate says this
 * cannot happen in the certified closed loop).  O(log d), d = transitions of the state. */
int relcheck_step(relcheck_state_t *state, const relcheck_level_t y[RELCHECK_MEAS_DIM]);

#endif
