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
#include "controller.h"

const relcheck_rational_t relcheck_inputs[RELCHECK_N_INPUTS][RELCHECK_INPUT_DIM] = {
    {{1LL, 1LL}},  /* 1 */
    {{2LL, 1LL}},  /* 2 */
};

/* the input applied in each state (an index into relcheck_inputs) */
static const uint8_t out_[RELCHECK_N_STATES] = {1, 0, 1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1, 0, 1, 1, 1};

/* the transitions of state q are first_[q] .. first_[q + 1] - 1, sorted by level */
static const uint8_t first_[RELCHECK_N_STATES + 1] = {0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32, 34, 36, 38, 40, 42, 44, 46, 48, 50, 52, 54};
static const relcheck_level_t level_[54][RELCHECK_MEAS_DIM] = {{0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}, {0}, {6}};
static const uint8_t to_[54] = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 15, 15, 16, 16, 17, 17, 18, 18, 19, 19, 20, 20, 21, 21, 22, 22, 23, 23, 24, 24, 25, 25, 26, 26, 0, 0};

/* the initial state of each first measurement, sorted by level */
#define N_INIT_ 1
static const relcheck_level_t init_level_[N_INIT_][RELCHECK_MEAS_DIM] = {{6}};
static const uint8_t init_to_[N_INIT_] = {0};

static int cmp_(const relcheck_level_t *a, const relcheck_level_t *b)
{
    int i;
    for (i = 0; i < RELCHECK_MEAS_DIM; i++) {
        if (a[i] < b[i]) return -1;
        if (a[i] > b[i]) return 1;
    }
    return 0;
}

/* the index in [lo, hi) of the row of keys equal to y, or -1 (binary search) */
static long find_(const relcheck_level_t (*keys)[RELCHECK_MEAS_DIM], long lo, long hi, const relcheck_level_t *y)
{
    while (lo < hi) {
        long mid = lo + (hi - lo) / 2;
        int c = cmp_(keys[mid], y);
        if (c == 0) return mid;
        if (c < 0) lo = mid + 1; else hi = mid;
    }
    return -1;
}

int relcheck_init(relcheck_state_t *state, const relcheck_level_t y0[RELCHECK_MEAS_DIM])
{
    long i = find_(init_level_, 0, N_INIT_, y0);
    if (i < 0) return RELCHECK_UNKNOWN;
    state->q = init_to_[i];
    return (int)out_[state->q];
}

int relcheck_step(relcheck_state_t *state, const relcheck_level_t y[RELCHECK_MEAS_DIM])
{
    long i;
    if (state->q >= RELCHECK_N_STATES) return RELCHECK_UNKNOWN;   /* not a state: refuse */
    i = find_(level_, (long)first_[state->q], (long)first_[state->q + 1], y);
    if (i < 0) return RELCHECK_UNKNOWN;
    state->q = to_[i];
    return (int)out_[state->q];
}
