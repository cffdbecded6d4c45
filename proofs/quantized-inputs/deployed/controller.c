/*
 * relcheck deployed controller (generated; do not edit)
 * Design: Quantized inputs: a 2-D plant with U = [0, 0.1] and U+03BB > 0
 * Reference: relcheck example (exercises eqs. assum_map, assum_R(epsilon), assum_Rcheck(epsilon))
 * Design SHA-256 (embedded): a986692a958a396f3df0978d3f938da001c4fde98f3e724d200c687c3f2f1753
 * Verdict: certified; ctrl.nonblocking.deployed: holds; thm4.deployed: holds
 *
 * 1 states, 1 distinct plant inputs, 2 transitions;
 * tables 34 bytes (const), state 1 byte(s).
 *
 * Measurements: pass y as integer levels k with y = DELTA * k, DELTA = 1/10.
 * See docs/deployment.md of relcheck for the API and the certificate.
 */
#include "controller.h"

const relcheck_rational_t relcheck_inputs[RELCHECK_N_INPUTS][RELCHECK_INPUT_DIM] = {
    {{1LL, 10LL}},  /* 0.1 */
};

/* the input applied in each state (an index into relcheck_inputs) */
static const uint8_t out_[RELCHECK_N_STATES] = {0};

/* the transitions of state q are first_[q] .. first_[q + 1] - 1, sorted by level */
static const uint8_t first_[RELCHECK_N_STATES + 1] = {0, 2};
static const relcheck_level_t level_[2][RELCHECK_MEAS_DIM] = {{1}, {2}};
static const uint8_t to_[2] = {0, 0};

/* the initial state of each first measurement, sorted by level */
#define N_INIT_ 1
static const relcheck_level_t init_level_[N_INIT_][RELCHECK_MEAS_DIM] = {{0}};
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
