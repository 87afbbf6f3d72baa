/* The adaptive engine: error-controlled integration of the tuvgen closed loop in one C call per run.
 *
 * It calls the CasADi-generated C of the loop (tuvgen/loop/adaptive.py generates and compiles it) through
 * function pointers, so no Python runs while a run is integrated and the calling thread has released the GIL.
 *
 * Methods (tableau.h): 2 = Rodas4 (L-stable Rosenbrock 4(3), the exact generated Jacobian and df/dt, Gustafsson's
 * predictive step-size control as in Hairer's rodas, cubic Hermite dense output), chosen by measurement
 * (BENCHMARKS_SIM.md): the observer poles (-70 +- 71i rad/s) make the loop stiff enough that the explicit pairs
 * are limited by stability, not accuracy. 4 = RODASP (Steinebach 1995: the same scheme, stages and error
 * estimate with other coefficients, rodas.f's METH = 3), the default of still-water runs since issue 24: under
 * the high-gain observer Rodas4's steps stay short long after the peaking (its error estimate), RODASP's do not
 * (0.43-0.6x the steps, BENCHMARKS_STIFF.md). 0 = Dormand-Prince 5(4), 1 = Tsitouras 5(4), both FSAL
 * with Hairer's PI control and 4th-order dense output, kept for comparison. 3 = ROS34PW2 (Rang & Angermann 2005:
 * an L-stable, stiffly accurate Rosenbrock-W method of order 3(2)): a W-method keeps its order with any matrix in
 * place of the Jacobian, so the Jacobian (and df/dt) may be evaluated only every jac_every accepted steps (and after
 * a rejected step and at every event), the step size then held (no new LU) while the controller would grow it by
 * less than 20 %. Measured on the Monte-Carlo study at sea (bench/bench_stiff.py, BENCHMARKS_STIFF.md): the
 * Jacobian is half of a Rodas4 step's time there, but a stale one costs more steps than it saves (every 3 steps
 * at best, ~ the fresh one's time); ROS34PW2 itself needs fewer evaluations than Rodas4 for controller A at a
 * tighter rtol (1e-3) but not for B, and its attitude error is larger: Rodas4 stays the default and the study's.
 *
 * Events: the integration lands exactly on every event time tseg[k] (a switch of the controller data c, with an
 * optional reset of a state range; the kinks of the towing-speed and reference ramps) and restarts there. The
 * saturation of the wings is not an event: its kink is a discontinuity of the Jacobian only, which the error
 * control sees as a locally larger error and steps across with a smaller step (the tests compare with a tight
 * DOP853 reference on saturating runs). Steps cross the nodes of a time signal (below) without landing on them:
 * the quintic Hermite is C2, so the loop, which takes a channel's value and two derivatives, has a kink in t
 * there (its third derivative jumps by ~ its interpolation error, ~1e-6 of the signal), which the error control
 * absorbs; landing on every node cut a step short at each (the heave's
 * nodes are ~0.19 s apart at Tp 8 s: 18 % of controller A's Rodas4 steps at sea, 39 % of B's; BENCHMARKS_SCALE.md).
 * The atan angle of attack of the observer model is discontinuous where
 * the estimated local flow reverses; a step at or below hmin is accepted (counted in nforced) instead of
 * chattering on that discontinuity.
 *
 * Output: on the grid t0 + j dt (j >= 1, and T itself) a trajectory row (the loop's accumulator layout, see
 * tuvgen.loop.vectors.accumulator: s, t, running max |attitude|, min v_x, min and max link tension, max tow
 * tension) and a sample row (vectors.sample_layout: u, y, aux) from the dense output and the generated output
 * function. The running extremes include every step end (and, for the attitude, the dense output within each
 * step refined by golden section); a step end's output row comes with the Jacobian evaluated there for the next
 * step (its fourth output, the same expressions as out's), but at an event. A run that stops early (attitude
 * limit, slack link, non-finite state, integrator failure) gets one more row at the time it stopped.
 *
 * CasADi calling convention: int f(const double** arg, double** res, long long* iw, double* w, int mem).
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under a strict -std=c99 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__SSE2__)
#include <emmintrin.h> /* SSE2: x86-64's baseline */
#endif
#include "tableau.h"

/* an element loop whose arrays never overlap (each its own stage, vector or output of the step) */
#define IVDEP _Pragma("GCC ivdep")

typedef long long cint;
typedef int (*cfun)(const double **arg, double **res, cint *iw, double *w, int mem);

typedef struct {
    cfun f;   /* (s, t, pp, pc, c, e) -> sdot (ns) */
    cfun out; /* (s, t, pp, pc, c, e) -> sample row (nout) */
    cfun jac; /* (s, t, pp, pc, c, e, de) -> J (ns x ns, column-major), the total df/dt (ns): d f/d t + d f/d e_sig . de,
                 de = d e_sig/dt (n_sig) the signal slots' rates, sdot (ns), and (row_in_jac) the sample row (nout)
                 out gives, when its pointer is not NULL (CasADi's generated code writes only the outputs asked) */
    cint sz_arg, sz_res, sz_iw, sz_w; /* the largest work sizes of the three */
    int ns, iatt, nx;                 /* loop state size, index of the attitude, plant state size */
    int nout, i_minvx, i_ten, nten;   /* sample row size; where min v_x and the link tensions are in it */
    int e_sig, n_sig;                 /* the e slots e_sig .. e_sig + n_sig - 1 a signal may fill (jac's de) */
    int row_in_jac; /* 1: jac's fourth output is out's row (loop_functions), bit for bit: the same expressions. Last in
                       the struct, so an integrator that does not know it reads the fields before it as they were */
} Model;

typedef struct {
    int method;          /* 0 DP5, 1 Tsit5, 2 Rodas4, 3 ROS34PW2 (W-method, Jacobian reused) */
    double rtol;
    const double *atol;  /* (ns) */
    double h0;           /* first step; <= 0: automatic */
    double hmax;         /* <= 0: none */
    double hmin;         /* > 0: a step at hmin is accepted whatever its error (counted as forced) */
    double beta;         /* PI control of the explicit pairs: 0.04 (Hairer's dopri5) */
    double dt;           /* sample spacing [s] */
    double att_limit;    /* [rad] */
    int stop_attitude;   /* end the run once the running max |attitude| exceeds att_limit */
    int stop_slack;      /* end the run once a link tension is <= 0 */
    int peak_refine;     /* 1: peak |attitude| from the dense output within each step */
    long long max_steps; /* attempted steps; beyond: status 5 */
    /* quiet check (linear tail prediction): stop with status 7 at a sample time t with t > t_quiet, t >= t_try,
       round(t / dt) a multiple of quiet_every, and max |x - x_end| < radius over the nx plant states */
    long long quiet_every; /* 0: off */
    double t_quiet, t_try, radius;
    const double *x_end;
    /* a time signal of the environment in sig_m channels (the tow point's heave, a gust of the current): nodes
       sig_t0 + j sig_dt, j < sig_n, each channel's (value, d/dt, d2/dt2) there; quintic Hermite between nodes
       (C2), held beyond the last. Before every call of the loop functions channel k's value and its two
       derivatives at t go to e[sig_e + 3 k], e[sig_e + 3 k + 1], e[sig_e + 3 k + 2] (within the model's
       e_sig .. e_sig + n_sig) */
    const double *sig;   /* (sig_n x 3 sig_m) row-major, or NULL */
    long long sig_n;
    double sig_t0, sig_dt;
    int sig_e, sig_m, e_size; /* where the signal goes in e, its channels, and the size of e */
    int emit_start;      /* 1: the first row is at t0 itself */
    int outputs;         /* 0: no sample rows (states and extremes only; the output function runs at step ends) */
    int jac_every;       /* ROS34PW2: accepted steps between Jacobian evaluations (>= 1) */
} Opts;

typedef struct {
    long long nsteps, naccept, nreject, nfev, njev, nlu, nout, nrows, nforced;
    double peak, t_peak, min_vx, min_ten, max_ten, max_tow; /* running extremes: read at entry, updated */
    double t_end, h_last;
    int status; /* 0 reached T, 1 attitude limit, 2 non-finite, 3 step size underflow, 4 row buffer full,
                   5 too many steps, 6 slack link, 7 quiet (ready for the linear tail) */
    double seconds;
} Stats;

typedef struct {
    const Model *m;
    const double **arg;
    double **res;
    cint *iw;
    double *w;
    const double *pp, *pc, *c, *e;
    double tt;
    long long nfev, njev, nout;
    const Opts *o;
    double *ebuf; /* a writable copy of e when a signal fills part of it */
    double *de;   /* (n_sig) d e_sig/dt for jac: the moving channels' first, second and third derivative, else 0 */
    double *sigv; /* (sig_m x 4) each channel's value and first three derivatives at sig_t (set_args) */
    int sig_third; /* 1: sigv holds the third derivatives at sig_t too */
    double sig_t; /* the time sigv and ebuf's signal slots are for (NAN: none yet): a step's last stages, its end's
                     Jacobian and outputs share one time, so the interpolant is evaluated once for them */
} Ctx;

/* the signal at t: for each channel k, v[4 k .. 4 k + 2] = value and two derivatives from the quintic Hermite
   interpolant of its nodes (one set of basis polynomials for all channels: third = 0), or v[4 k + 3] alone, the
   third derivative (third = 1): only the Jacobian's df/dt needs it, at a time whose values are already in v (its
   step's last stages), so the stages' and the samples' calls skip its polynomials; the same expressions
   either way, so the same bits */
static void signal_at(const Opts *o, double t, double *v, int third) {
    double u = (t - o->sig_t0) / o->sig_dt;
    long long j = (long long)u; /* floor(u) for |u| < 2^63, without a call into libm */
    if ((double)j > u) j--;
    if (j < 0) { j = 0; u = 0; }
    if (j >= o->sig_n - 1) { j = o->sig_n - 2; u = (double)(o->sig_n - 1); }
    double s = u - (double)j, h = o->sig_dt, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    const int m = o->sig_m;
    const double *a = o->sig + (size_t)3 * m * j, *b = a + 3 * m;
    if (third) {
        double F[6] = {-60 + 360 * s - 360 * s2, -36 + 192 * s - 180 * s2, -9 + 36 * s - 30 * s2,
                       60 - 360 * s + 360 * s2, -24 + 168 * s - 180 * s2, 3 - 24 * s + 30 * s2};
        for (int k = 0; k < m; k++, a += 3, b += 3, v += 4) {
            double y[6] = {a[0], h * a[1], h * h * a[2], b[0], h * b[1], h * h * b[2]};
            double dddp = 0;
            for (int i = 0; i < 6; i++) dddp += F[i] * y[i];
            v[3] = dddp / (h * h * h);
        }
        return;
    }
    double H[6] = {1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5,
                   10 * s3 - 15 * s4 + 6 * s5, -4 * s3 + 7 * s4 - 3 * s5, 0.5 * s3 - s4 + 0.5 * s5};
    double D[6] = {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, s - 4.5 * s2 + 6 * s3 - 2.5 * s4,
                   30 * s2 - 60 * s3 + 30 * s4, -12 * s2 + 28 * s3 - 15 * s4, 1.5 * s2 - 4 * s3 + 2.5 * s4};
    double E[6] = {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 1 - 9 * s + 18 * s2 - 10 * s3,
                   60 * s - 180 * s2 + 120 * s3, -24 * s + 84 * s2 - 60 * s3, 3 * s - 12 * s2 + 10 * s3};
    for (int k = 0; k < m; k++, a += 3, b += 3, v += 4) {
        double y[6] = {a[0], h * a[1], h * h * a[2], b[0], h * b[1], h * h * b[2]};
        double p = 0, dp = 0, ddp = 0;
        for (int i = 0; i < 6; i++) { p += H[i] * y[i]; dp += D[i] * y[i]; ddp += E[i] * y[i]; }
        v[0] = p; v[1] = dp / h; v[2] = ddp / (h * h);
    }
}

static void set_args(Ctx *x, double t, const double *s) {
    x->tt = t;
    if (x->ebuf && !(t == x->sig_t)) {
        x->sig_t = t;
        x->sig_third = 0;
        const double *v = x->sigv;
        double *eb = x->ebuf + x->o->sig_e;
        signal_at(x->o, t, x->sigv, 0);
        for (int k = 0; k < x->o->sig_m; k++, v += 4, eb += 3) { eb[0] = v[0]; eb[1] = v[1]; eb[2] = v[2]; }
    }
    x->arg[0] = s; x->arg[1] = &x->tt; x->arg[2] = x->pp; x->arg[3] = x->pc; x->arg[4] = x->c; x->arg[5] = x->e;
    x->arg[6] = x->de;
}

static int eval_f(Ctx *x, double t, const double *s, double *sdot) {
    set_args(x, t, s);
    x->res[0] = sdot;
    x->nfev++;
    return x->m->f(x->arg, x->res, x->iw, x->w, 0);
}

/* J, the total df/dt (through the signal too: every moving channel's value, first and second derivative
   advance with its first, second and third, de; the generated jac adds d f/d e_sig . de, one directional
   derivative for all channels) and f */
static int eval_jac_row(Ctx *x, double t, const double *s, double *J, double *dfdt, double *sdot, double *row);
static int eval_jac(Ctx *x, double t, const double *s, double *J, double *dfdt, double *sdot) {
    return eval_jac_row(x, t, s, J, dfdt, sdot, NULL);
}

/* eval_jac, and the sample row at (t, s) too when row is not NULL (the model's jac has it: row_in_jac) */
static int eval_jac_row(Ctx *x, double t, const double *s, double *J, double *dfdt, double *sdot, double *row) {
    set_args(x, t, s);
    if (x->ebuf) { /* the signal at t is in sigv (set_args), its third derivative once asked for */
        if (!x->sig_third) { signal_at(x->o, t, x->sigv, 1); x->sig_third = 1; }
        double *d = x->de + (x->o->sig_e - x->m->e_sig);
        const double *v = x->sigv;
        for (int k = 0; k < x->o->sig_m; k++, v += 4, d += 3) { d[0] = v[1]; d[1] = v[2]; d[2] = v[3]; }
    }
    x->res[0] = J; x->res[1] = dfdt; x->res[2] = sdot;
    if (x->m->row_in_jac) x->res[3] = row;
    x->njev++;
    if (row) x->nout++;
    return x->m->jac(x->arg, x->res, x->iw, x->w, 0);
}

static int eval_out(Ctx *x, double t, const double *s, double *o) {
    set_args(x, t, s);
    x->res[0] = o;
    x->nout++;
    return x->m->out(x->arg, x->res, x->iw, x->w, 0);
}

/* ---------------------------------------------------------------- linear algebra, norms, dense output */
/* fmax of two magnitudes (never -0) without libm's call: the larger, or the one that is not NaN (both NaN: a NaN,
   which errnorm's isfinite turns into 1e300 whichever NaN it is) */
static inline double max_abs(double a, double b) { return (a > b || b != b) ? a : b; }

static double errnorm(int n, const double *e, const double *y0, const double *y1, double rtol, const double *atol) {
    double s = 0;
    for (int i = 0; i < n; i++) {
        double q = e[i] / (atol[i] + rtol * max_abs(fabs(y0[i]), fabs(y1[i])));
        s += q * q;
    }
    s = sqrt(s / n);
    return isfinite(s) ? s : 1e300;
}

/* LU and its solve on the small dense loop Jacobian: the columns are handled through restrict pointers so that the
   compiler vectorises the inner loops (one column never overlaps another); every element sees the same IEEE
   operations in the same order as the plain loops (no reassociation, no FMA at the default -O2), so the results
   are bit for bit those of the plain loops (lu_plain, which tests compare them with). */
/* column k of the LU (column-major, in place): the pivot (partial pivoting) into piv[k], the rows swapped, the
   multipliers below the diagonal scaled; the column, or NULL when it is singular. lu_plain and lu differ only in
   the update that follows. */
static inline double *lu_column(int n, double *a, int *restrict piv, int k) {
    const double *col = a + (size_t)k * n;
    int p = k;
    double mx = fabs(col[k]);
    for (int i = k + 1; i < n; i++) if (fabs(col[i]) > mx) { mx = fabs(col[i]); p = i; }
    piv[k] = p;
    if (!(mx > 0)) return NULL;
    if (p != k) for (int j = 0; j < n; j++) { double t = a[k + j * n]; a[k + j * n] = a[p + j * n]; a[p + j * n] = t; }
    double *restrict ak = a + (size_t)k * n; /* after the swap, which writes this column through a */
    double inv = 1.0 / ak[k];
    for (int i = k + 1; i < n; i++) ak[i] *= inv;
    return ak;
}

static int lu_plain(int n, double *a, int *restrict piv) { /* column-major, in place, partial pivoting; 1: singular */
    for (int k = 0; k < n; k++) {
        double *restrict ak = lu_column(n, a, piv, k);
        if (!ak) return 1;
        for (int j = k + 1; j < n; j++) {
            double *restrict aj = a + (size_t)j * n;
            const double akj = aj[k];
            if (akj != 0) for (int i = k + 1; i < n; i++) aj[i] -= ak[i] * akj;
        }
    }
    return 0;
}

/* a[i] -= b[i] * s for i in [lo, n): two elements at a time through SSE2 (each lane the scalar IEEE multiply and
   subtract; x86-64's baseline), the odd one alone; plain elsewhere */
static inline void sub_scaled(double *restrict a, const double *restrict b, double s, int lo, int n) {
    int i = lo;
#if defined(__SSE2__)
    const __m128d vs = _mm_set1_pd(s);
    for (; i + 1 < n; i += 2) _mm_storeu_pd(a + i, _mm_sub_pd(_mm_loadu_pd(a + i), _mm_mul_pd(_mm_loadu_pd(b + i), vs)));
#endif
    for (; i < n; i++) a[i] -= b[i] * s; /* the odd one (every one without SSE2) */
}

/* lu_plain with its update (~85 % of the operations at n = 10) two elements at a time: 0.71x its instructions,
   code as compact (the factorisation runs once a step, between the loop's Jacobian and f, whose code evicts it
   from the instruction cache: a completely unrolled one at n = 10, 17 KB, had 0.6x the instructions but 33x the
   instruction-cache misses; callgrind on the study at sea) */
static int lu(int n, double *a, int *restrict piv) {
    for (int k = 0; k < n; k++) {
        double *restrict ak = lu_column(n, a, piv, k);
        if (!ak) return 1;
        for (int j = k + 1; j < n; j++) {
            double *restrict aj = a + (size_t)j * n;
            const double akj = aj[k];
            if (akj != 0) sub_scaled(aj, ak, akj, k + 1, n);
        }
    }
    return 0;
}

/* The solve's body, written once and compiled for any n (lusolve_any) and at the loop sizes of the one- and
   two-segment cable (4 to 12 states) fixed when compiled (lusolve_N, UNROLL): there the compiler unrolls the
   loops completely and keeps x, the permuted right-hand side, in registers. The back substitution is a chain of
   divisions, each waiting for the one before; through memory every link of it also waited for a store and its
   reload (measured: the solves were the integrator's largest own cost at sea, six a Rodas4 step). Every element
   sees the same operations in the same order in both (no reassociation, no FMA): bit for bit the plain loops. */
#define SOLVE_BODY(n, x, U)                                                                                         \
    U for (int k = 0; k < (n); k++) { int p = piv[k]; if (p != k) { double t = b[k]; b[k] = b[p]; b[p] = t; } }    \
    U for (int i = 0; i < (n); i++) x[i] = b[i];                                                                    \
    U for (int k = 0; k < (n); k++) {                                                                               \
        const double bk = x[k], *restrict ak = a + (size_t)k * (n);                                                 \
        U for (int i = k + 1; i < (n); i++) x[i] -= ak[i] * bk;                                                     \
    }                                                                                                               \
    U for (int k = (n) - 1; k >= 0; k--) {                                                                          \
        const double *restrict ak = a + (size_t)k * (n);                                                            \
        x[k] /= ak[k];                                                                                              \
        const double bk = x[k];                                                                                     \
        U for (int i = 0; i < k; i++) x[i] -= ak[i] * bk;                                                           \
    }                                                                                                               \
    U for (int i = 0; i < (n); i++) b[i] = x[i];
#define NO_UNROLL
#define UNROLL _Pragma("GCC unroll 16")

static void lusolve_any(int n, const double *restrict a, const int *restrict piv, double *restrict b) {
    double x[n];
    SOLVE_BODY(n, x, NO_UNROLL)
}

#define LUSOLVE_FIXED(N)                                                                                            \
    static void lusolve_##N(const double *restrict a, const int *restrict piv, double *restrict b) {               \
        double x[N];                                                                                                \
        SOLVE_BODY(N, x, UNROLL)                                                                                    \
    }
LUSOLVE_FIXED(4)
LUSOLVE_FIXED(6)
LUSOLVE_FIXED(8)
LUSOLVE_FIXED(10)
LUSOLVE_FIXED(12)

/* G = 1/(h gamma) I - J as -J with gi added on the diagonal, and its LU (lu's status) */
static inline __attribute__((always_inline)) void shifted(int n, const double *restrict J, double gi,
                                                           double *restrict G) {
    for (int q = 0; q < n * n; q++) G[q] = -J[q];
    for (int i = 0; i < n; i++) G[i + i * n] += gi;
}

static int factor(int n, const double *J, double gi, double *G, int *piv) {
    switch (n) { /* the copy at a size fixed when compiled: vectorised */
    case 4: shifted(4, J, gi, G); break;
    case 6: shifted(6, J, gi, G); break;
    case 8: shifted(8, J, gi, G); break;
    case 10: shifted(10, J, gi, G); break;
    case 12: shifted(12, J, gi, G); break;
    default: shifted(n, J, gi, G);
    }
    return lu(n, G, piv);
}

static void lusolve(int n, const double *restrict a, const int *restrict piv, double *restrict b) {
    switch (n) {
    case 4: lusolve_4(a, piv, b); break;
    case 6: lusolve_6(a, piv, b); break;
    case 8: lusolve_8(a, piv, b); break;
    case 10: lusolve_10(a, piv, b); break;
    case 12: lusolve_12(a, piv, b); break;
    default: lusolve_any(n, a, piv, b);
    }
}

/* the LU and one solve of the n x n column-major a (overwritten by its factors) and b (by the solution), through
   the integrator's LU and fixed-size solve where there is one (fixed != 0) or the plain loops: tests compare the
   two, bit for bit, and both with numpy. Returns lu's status (1: singular) */
int tuv_lu_solve(int n, double *a, double *b, int fixed) {
    int *piv = calloc((size_t)n, sizeof(int));
    int bad = fixed ? lu(n, a, piv) : lu_plain(n, a, piv);
    if (!bad) {
        if (fixed) lusolve(n, a, piv, b);
        else lusolve_any(n, a, piv, b);
    }
    free(piv);
    return bad;
}

typedef struct {
    int kind; /* 0 explicit pair (its own interpolant), 1 cubic Hermite */
    int n;
    const double *P;
    double *const *k;
    const double *y0, *f0, *y1, *f1;
    double h;
} Dense;

/* the dense output at t + th h: all components (comp < 0) or one */
static void dense(const Dense *d, double th, double *out, int comp) {
    int a = comp >= 0 ? comp : 0, b = comp >= 0 ? comp + 1 : d->n;
    if (d->kind == 0) {
        double w[7];
        for (int i = 0; i < 7; i++) {
            const double *p = d->P + 4 * i;
            w[i] = th * (p[0] + th * (p[1] + th * (p[2] + th * p[3])));
        }
        for (int c = a; c < b; c++) {
            double s = 0;
            for (int i = 0; i < 7; i++) s += w[i] * d->k[i][c];
            out[comp >= 0 ? 0 : c] = d->y0[c] + d->h * s;
        }
    } else { /* h10 * h * f0 is (h10 * h) * f0: the products hoisted are the same */
        double h00 = (1 + 2 * th) * (1 - th) * (1 - th), h10 = th * (1 - th) * (1 - th);
        double h01 = th * th * (3 - 2 * th), h11 = th * th * (th - 1), h10h = h10 * d->h, h11h = h11 * d->h;
        const double *restrict y0 = d->y0, *restrict f0 = d->f0, *restrict y1 = d->y1, *restrict f1 = d->f1;
        if (comp >= 0) out[0] = h00 * y0[comp] + h10h * f0[comp] + h01 * y1[comp] + h11h * f1[comp];
        else {
            IVDEP for (int c = 0; c < d->n; c++) out[c] = h00 * y0[c] + h10h * f0[c] + h01 * y1[c] + h11h * f1[c];
        }
    }
}

static double dense_att(const Dense *d, double th, int iatt) {
    double v;
    dense(d, th, &v, iatt);
    return fabs(v);
}

/* the peak of |attitude| on one accepted step [t, t + h] (its end value att1 given): 8 points of the dense
   output, then golden section on an interior maximum (the high-gain observer's peaking lasts a few steps) */
static void step_peak(const Dense *d, int iatt, double t, double h, double att1, int refine, double *peak, double *tpk) {
    if (att1 > *peak) { *peak = att1; *tpk = t + h; }
    if (!refine) return;
    enum { M = 8 };
    double v[M + 1];
    v[0] = fabs(d->y0[iatt]);
    v[M] = att1;
    for (int j = 1; j < M; j++) v[j] = dense_att(d, (double)j / M, iatt);
    for (int j = 1; j < M; j++) {
        if (v[j] >= v[j - 1] && v[j] >= v[j + 1] && v[j] > *peak - 1e-3) {
            double a = (double)(j - 1) / M, b = (double)(j + 1) / M, g = 0.6180339887498949;
            double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = dense_att(d, x1, iatt), f2 = dense_att(d, x2, iatt);
            for (int it = 0; it < 30; it++) {
                if (f1 > f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = dense_att(d, x1, iatt); }
                else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = dense_att(d, x2, iatt); }
            }
            double xm = 0.5 * (a + b), fm = dense_att(d, xm, iatt);
            if (fm > *peak) { *peak = fm; *tpk = t + xm * h; }
        }
        if (v[j] > *peak) { *peak = v[j]; *tpk = t + (double)j / M * h; }
    }
}

/* the running extremes from one sample row */
static void take_extremes(const Model *m, const double *row, Stats *st) {
    st->min_vx = fmin(st->min_vx, row[m->i_minvx]);
    for (int i = 0; i < m->nten; i++) {
        double T = row[m->i_ten + i];
        st->min_ten = fmin(st->min_ten, T);
        st->max_ten = fmax(st->max_ten, T);
    }
    if (m->nten > 0) st->max_tow = fmax(st->max_tow, row[m->i_ten]);
}

/* one trajectory row: s, t, peak, min_vx, min_ten, max_ten, max_tow (vectors.accumulator) */
static void write_traj(const Model *m, double *dst, const double *s, double t, const Stats *st) {
    memcpy(dst, s, (size_t)m->ns * sizeof(double));
    double *q = dst + m->ns;
    q[0] = t; q[1] = st->peak; q[2] = st->min_vx; q[3] = st->min_ten; q[4] = st->max_ten; q[5] = st->max_tow;
}

/* the work arrays of the generated functions (sized by their _work() maxima), the parameter vectors, and no signal */
static void ctx_open(Ctx *x, const Model *m, const double *pp, const double *pc, const double *c, const double *e) {
    memset(x, 0, sizeof *x);
    x->m = m;
    x->arg = calloc((size_t)(m->sz_arg > 7 ? m->sz_arg : 7), sizeof(double *));
    x->res = calloc((size_t)(m->sz_res > 3 ? m->sz_res : 3), sizeof(double *));
    x->iw = calloc((size_t)m->sz_iw + 1, sizeof(cint));
    x->w = calloc((size_t)m->sz_w + 1, sizeof(double));
    x->de = calloc((size_t)(m->n_sig > 0 ? m->n_sig : 1), sizeof(double)); /* no signal: the rates stay 0 */
    x->pp = pp; x->pc = pc; x->c = c; x->e = e;
}

static void ctx_close(Ctx *x) {
    free(x->arg); free(x->res); free(x->iw); free(x->w); free(x->ebuf); free(x->de); free(x->sigv);
}

/* ---------------------------------------------------------------- one Rosenbrock step's stages
 * The stages K_1..K_nst of one step from (t, y) with kk[0] = f(t, y) and G's LU (G = 1/(h gamma) I - J), into
 * kk[1..nst], and the new solution ynew and the error estimate err. Every element sees the operations of the
 * plain per-element loops in their order (tmp_i = y_i + A_s0 K_0,i + A_s1 K_1,i + ..., K_i = f_i + C_s0/h K_0,i
 * + ... + (h GAMMA_s) f_t,i; ynew_i = y_i + M_0 K_0,i + ...; err_i = 0 + E_0 K_0,i + ...): the loops run over
 * the stages outside and the elements inside, through restrict pointers, so that at a size fixed when compiled
 * (ros_stages_N: always inlined with n constant) the compiler unrolls and vectorises them; at an unknown n
 * they stayed scalar loops of loops (~3 000 instructions a step at n = 10, measured with callgrind). */
typedef struct {
    int nst;
    const double *A, *C, *ALPHA, *GAMMA, *M, *E;
} Tableau;


static inline __attribute__((always_inline)) void ros_body(int n, Ctx *x, const Tableau *tb, double t, double h,
                                                            const double *restrict y, double *const *kk,
                                                            double *restrict tmp, const double *restrict dfdt,
                                                            const double *G, const int *piv, double *restrict ynew,
                                                            double *restrict err) {
    for (int s = 0; s < tb->nst; s++) {
        double *restrict K = kk[1 + s];
        if (s == 0) memcpy(K, kk[0], (size_t)n * sizeof(double));
        else {
            IVDEP for (int i = 0; i < n; i++) tmp[i] = y[i];
            for (int q = 0; q < s; q++) {
                const double c = tb->A[s * (s - 1) / 2 + q], *restrict kq = kk[1 + q];
                IVDEP for (int i = 0; i < n; i++) tmp[i] += c * kq[i];
            }
            eval_f(x, t + tb->ALPHA[s] * h, tmp, K);
        }
        for (int q = 0; q < s; q++) {
            const double hc = tb->C[s * (s - 1) / 2 + q] / h, *restrict kq = kk[1 + q];
            IVDEP for (int i = 0; i < n; i++) K[i] += hc * kq[i];
        }
        if (tb->GAMMA[s] != 0) {
            const double hg = h * tb->GAMMA[s]; /* h * GAMMA_s * f_t,i is (h * GAMMA_s) * f_t,i: the same product */
            IVDEP for (int i = 0; i < n; i++) K[i] += hg * dfdt[i];
        }
        lusolve(n, G, piv, K);
    }
    IVDEP for (int i = 0; i < n; i++) { ynew[i] = y[i]; err[i] = 0; }
    for (int q = 0; q < tb->nst; q++) {
        const double cm = tb->M[q], ce = tb->E[q], *restrict kq = kk[1 + q];
        IVDEP for (int i = 0; i < n; i++) { ynew[i] += cm * kq[i]; err[i] += ce * kq[i]; }
    }
}

#define ROS_FIXED(N)                                                                                                \
    static void ros_stages_##N(Ctx *x, const Tableau *tb, double t, double h, const double *y, double *const *kk, \
                               double *tmp, const double *dfdt, const double *G, const int *piv, double *ynew,    \
                               double *err) {                                                                     \
        ros_body(N, x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err);                                             \
    }
ROS_FIXED(4)
ROS_FIXED(6)
ROS_FIXED(8)
ROS_FIXED(10)
ROS_FIXED(12)

static void ros_stages(int n, Ctx *x, const Tableau *tb, double t, double h, const double *y, double *const *kk,
                       double *tmp, const double *dfdt, const double *G, const int *piv, double *ynew, double *err) {
    switch (n) {
    case 4: ros_stages_4(x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err); break;
    case 6: ros_stages_6(x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err); break;
    case 8: ros_stages_8(x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err); break;
    case 10: ros_stages_10(x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err); break;
    case 12: ros_stages_12(x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err); break;
    default: ros_body(n, x, tb, t, h, y, kk, tmp, dfdt, G, piv, ynew, err);
    }
}

/* ---------------------------------------------------------------- the integrator
 * s0 (ns) at t0 (a sample time); integrate to T. Segments: nseg start times tseg (sorted; those <= t0 are
 * already active, the last of them is the current one), controller data cseg (nseg x nc); reset[k] != 0 zeroes
 * states [reset_lo, reset_hi) when segment k starts during this call. traj (Kmax x (ns + 6)), rows
 * (Kmax x nout): one row per sample time t0 + j dt in (t0, T], plus T itself, plus a final row where a run
 * stops early. st: the running extremes are read from it at entry (the caller initialises them) and
 * updated; the rest is set. Returns st->status. */
int tuv_integrate(const Model *m, const Opts *o, const double *s0, double t0, double T, const double *pp,
                  const double *pc, const double *e, int nseg, const double *tseg, const double *cseg, int nc,
                  const int *reset, int reset_lo, int reset_hi, double *traj, double *rows, long long Kmax, Stats *st) {
    struct timespec ts0, ts1;
    clock_gettime(CLOCK_MONOTONIC, &ts0);
    const int n = m->ns, iatt = m->iatt, ntr = m->ns + 6;
    st->nsteps = st->naccept = st->nreject = st->nfev = st->njev = st->nlu = st->nout = st->nrows = st->nforced = 0;
    st->status = 0;
    Ctx x;
    ctx_open(&x, m, pp, pc, NULL, e);
    x.o = o;
    if (o->sig && o->sig_n >= 2 && o->sig_m >= 1) { /* (the caller checks sig_e .. sig_e + 3 sig_m within e_sig, n_sig) */
        x.ebuf = calloc((size_t)o->e_size, sizeof(double));
        memcpy(x.ebuf, e, (size_t)o->e_size * sizeof(double));
        x.e = x.ebuf;
        x.sigv = calloc((size_t)o->sig_m * 4, sizeof(double));
        x.sig_t = NAN;
    }
    double *buf = calloc((size_t)n * 24 + (size_t)n * n * 2 + (size_t)m->nout * 2 + 8, sizeof(double));
    int *piv = calloc((size_t)n, sizeof(int));
    double *y = buf, *ynew = y + n, *tmp = ynew + n, *err = tmp + n, *f1 = err + n, *dfdt = f1 + n, *y0k = dfdt + n;
    double *f0k = y0k + n, *smp = f0k + n;
    double *kk[7];
    for (int i = 0; i < 7; i++) kk[i] = smp + n + i * n;
    double *J = kk[6] + n, *G = J + (size_t)n * n, *obuf = G + (size_t)n * n, *obuf2 = obuf + m->nout;
    const double *TA, *TC, *TE, *TP;
    if (o->method == 1) { TA = TS5_A; TC = TS5_C; TE = TS5_E; TP = TS5_P; }
    else { TA = DP5_A; TC = DP5_C; TE = DP5_E; TP = DP5_P; }
    const int rodasp = o->method == 4, rodas = o->method == 2 || rodasp, rosw = o->method == 3;
    const int implicit = rodas || rosw;
    /* the Rosenbrock tableau in the transformed form (tableau.h) */
    const int nst = rodas ? 6 : 4;
    const double *RA = rodasp ? RP4_A : rodas ? RO4_A : RW3_A, *RC = rodasp ? RP4_C : rodas ? RO4_C : RW3_C;
    const double *RM = rodasp ? RP4_M : rodas ? RO4_M : RW3_M, *RE = rodasp ? RP4_E : rodas ? RO4_E : RW3_E;
    const double *RAL = rodasp ? RP4_ALPHA : rodas ? RO4_ALPHA : RW3_ALPHA;
    const double *RG = rodasp ? RP4_GAMMA : rodas ? RO4_GAMMA : RW3_GAMMA;
    const double expo_r = rodas ? 0.25 : 1.0 / 3.0; /* 1 / (embedded order + 1) */
    const Tableau tab = {nst, RA, RC, RAL, RG, RM, RE};
    const int jac_every = o->jac_every > 0 ? o->jac_every : 1;
    int jac_age = 0; /* accepted steps since J was evaluated (ROS34PW2) */
    const double dt = o->dt, teps = 1e-12 * fmax(1.0, fabs(T));

    memcpy(y, s0, (size_t)n * sizeof(double));
    double t = t0;
    int seg = 0;
    while (seg + 1 < nseg && tseg[seg + 1] <= t0 + 1e-9 * fmax(1.0, fabs(t0))) seg++;
    x.c = cseg + (size_t)seg * nc;
    long long j_next = 1;                                   /* next sample: t0 + j_next dt */
    long long j_base = (long long)llround(t0 / dt);         /* t0's index on the global grid (quiet checks) */
    int status = 0, stop = 0;
    double hmax = o->hmax > 0 ? o->hmax : (T - t0);
    if (o->emit_start && Kmax > 0) {
        double *row = o->outputs ? rows : obuf2;
        eval_out(&x, t, y, row);
        take_extremes(m, row, st);
        write_traj(m, traj, y, t, st);
        st->nrows = 1;
    }
    if (implicit) eval_jac(&x, t, y, J, dfdt, kk[0]);
    else eval_f(&x, t, y, kk[0]);
    double h = o->h0;
    if (!(h > 0)) { /* Hairer's starting step, simplified */
        double d0 = 0, d1 = 0;
        for (int i = 0; i < n; i++) {
            double sk = o->atol[i] + o->rtol * fabs(y[i]);
            d0 += (y[i] / sk) * (y[i] / sk);
            d1 += (kk[0][i] / sk) * (kk[0][i] / sk);
        }
        d0 = sqrt(d0 / n); d1 = sqrt(d1 / n);
        h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
        h = fmin(h, 0.1);
    }
    h = fmin(h, hmax);
    if (o->hmin > 0 && h < o->hmin) h = o->hmin;
    double facold = 1e-4, hacc = 0, erracc = 0;
    int last_rejected = 0, first = 1, need_lu = 1;
    double h_lu = -1;
    const double safe = 0.9, expo1 = 0.2 - o->beta * 0.75;

    while (t < T - teps && !stop) {
        double tev = T; /* the next event: a segment start or T */
        if (seg + 1 < nseg && tseg[seg + 1] < tev) tev = tseg[seg + 1];
        int landing = 0;
        if (t + 1.01 * h >= tev) { h = tev - t; landing = 1; }
        if (h < 1e-14 * fmax(1.0, fabs(t))) { status = 3; break; }
        if (st->nsteps >= o->max_steps) { status = 5; break; }
        st->nsteps++;
        double en;
        if (!implicit) {
            for (int s = 1; s < 7; s++) {
                for (int i = 0; i < n; i++) {
                    double acc = 0;
                    for (int q = 0; q < s; q++) acc += TA[7 * s + q] * kk[q][i];
                    tmp[i] = y[i] + h * acc;
                }
                if (s == 6) memcpy(ynew, tmp, (size_t)n * sizeof(double));
                eval_f(&x, t + TC[s] * h, tmp, kk[s]);
            }
            for (int i = 0; i < n; i++) {
                double acc = 0;
                for (int q = 0; q < 7; q++) acc += TE[q] * kk[q][i];
                err[i] = h * acc;
            }
            en = errnorm(n, err, y, ynew, o->rtol, o->atol);
        } else {
            if (need_lu || h != h_lu) {
                double gi = 1.0 / (h * RG[0]);
                st->nlu++;
                if (factor(n, J, gi, G, piv)) { h *= 0.5; last_rejected = 1; st->nreject++; continue; }
                need_lu = 0; h_lu = h;
            }
            ros_stages(n, &x, &tab, t, h, y, kk, tmp, dfdt, G, piv, ynew, err);
            en = errnorm(n, err, y, ynew, o->rtol, o->atol);
        }
        int at_hmin = o->hmin > 0 && h <= o->hmin * 1.000001;
        if (en >= 1e299 && at_hmin) { status = 2; break; } /* non-finite even at the smallest step: diverged */
        int forced = en > 1.0 && at_hmin;
        if (en > 1.0 && !forced) { /* ---- reject */
            st->nreject++;
            if (!implicit) h = h / fmin(5.0, pow(en, expo1) / safe);
            else h = h / fmax(1.0 / 6.0, fmin(5.0, pow(en, expo_r) / safe));
            if (rosw && jac_age > 0) { /* a stale Jacobian may be why: a fresh one at (t, y) (f there is kk[0]) */
                eval_jac(&x, t, y, J, dfdt, tmp);
                jac_age = 0; need_lu = 1;
            }
            if (en >= 1e299) h = fmin(h, 0.1 * (tev - t)); /* a non-finite trial: cut hard */
            last_rejected = 1;
            if (o->hmin > 0 && h < o->hmin) h = o->hmin;
            continue;
        }
        /* ---- accept */
        int jac_row = 0; /* obuf2 holds the step end's sample row from the Jacobian's call */
        st->naccept++;
        if (forced) st->nforced++;
        Dense d;
        d.n = n; d.h = h; d.y0 = y0k; d.y1 = ynew; d.f0 = f0k; d.f1 = f1; d.P = TP; d.k = kk;
        memcpy(y0k, y, (size_t)n * sizeof(double));
        memcpy(f0k, kk[0], (size_t)n * sizeof(double));
        double hn;
        if (!implicit) {
            d.kind = 0;
            double fac = pow(en, expo1) / pow(facold, o->beta);
            fac = fmax(0.1, fmin(5.0, fac / safe));
            facold = fmax(en, 1e-4);
            hn = h / fac;
            memcpy(f1, kk[6], (size_t)n * sizeof(double)); /* FSAL */
        } else {
            d.kind = 1;
            int fresh = 1;
            if (rodas || ++jac_age >= jac_every) { /* the next step's J and f, and the Hermite end slope */
                /* and the step end's sample row for the running extremes, where the step ends at t + h (not on an
                   event, whose time t + h may miss by an ulp): the out call it saves cost ~6x the row's share of
                   the Jacobian (the row's terms are the Jacobian's own; measured: 104 operations more in the C2
                   n = 1 lqi-hgo Jacobian against out's 612) */
                jac_row = m->row_in_jac && !landing;
                eval_jac_row(&x, t + h, ynew, J, dfdt, f1, jac_row ? obuf2 : NULL);
                need_lu = 1; jac_age = 0;
            } else {
                eval_f(&x, t + h, ynew, f1);
                fresh = 0;
            }
            double fac0 = fmax(1.0 / 6.0, fmin(5.0, pow(en, expo_r) / safe));
            if (!first) { /* Gustafsson */
                double facgus = fmax(1.0 / 6.0, fmin(5.0, (hacc / h) * pow(en * en / erracc, expo_r) / safe));
                fac0 = fmax(fac0, facgus);
            }
            hn = h / fac0;
            hacc = h; erracc = fmax(1e-2, en); first = 0;
            if (rosw && !fresh && hn >= h && hn <= 1.2 * h) hn = h; /* hold h: the factorisation stays valid */
        }
        if (last_rejected) hn = fmin(hn, h);
        last_rejected = 0;
        double t1 = landing ? tev : t + h;
        int finite = 1;
        for (int i = 0; i < n; i++) if (!isfinite(ynew[i])) finite = 0;
        if (!finite) { status = 2; break; }
        /* samples in (t, t1] on the grid, and T itself */
        int end_sampled = 0;
        for (;;) {
            double ts = t0 + (double)j_next * dt;
            int is_T = 0;
            if (ts > T - teps) { ts = T; is_T = 1; }
            if (ts > t1 + 1e-12 * fmax(1.0, fabs(t1)) || st->nrows >= Kmax) break;
            double th = (ts - t) / h;
            if (th > 1) th = 1;
            dense(&d, th, smp, -1);
            if (o->outputs) {
                double *row = rows + (size_t)st->nrows * m->nout;
                eval_out(&x, ts, smp, row);
                take_extremes(m, row, st);
            }
            double a = fabs(smp[iatt]);
            if (a > st->peak) { st->peak = a; st->t_peak = ts; }
            write_traj(m, traj + (size_t)st->nrows * ntr, smp, ts, st);
            st->nrows++;
            j_next++;
            if (th >= 1 && o->outputs) end_sampled = 1;
            if (o->quiet_every > 0 && !is_T && ts > o->t_quiet + 1e-6 && ts >= o->t_try - 1e-9
                && (j_base + j_next - 1) % o->quiet_every == 0) {
                double dev = 0;
                for (int i = 0; i < m->nx; i++) dev = fmax(dev, fabs(smp[i] - o->x_end[i]));
                if (dev < o->radius && th >= 1) { status = 7; stop = 1; break; } /* quiet at the step's end */
                if (dev < o->radius) { /* quiet inside the step: end the run at this sample, state from the dense output */
                    memcpy(ynew, smp, (size_t)n * sizeof(double));
                    t1 = ts; status = 7; stop = 1; end_sampled = o->outputs;
                    break;
                }
            }
            if (is_T) break;
        }
        /* the step end's outputs for the running extremes (the last sample's, when it is the step end; the
           Jacobian's, when it gave them at this very state: not after a quiet stop inside the step) */
        if (!end_sampled) {
            if (!(jac_row && !stop)) eval_out(&x, t1, ynew, obuf2);
            take_extremes(m, obuf2, st);
        }
        if (!stop) step_peak(&d, iatt, t, h, fabs(ynew[iatt]), o->peak_refine, &st->peak, &st->t_peak);
        t = t1;
        memcpy(y, ynew, (size_t)n * sizeof(double));
        memcpy(kk[0], f1, (size_t)n * sizeof(double));
        h = fmin(hn, hmax);
        if (o->hmin > 0 && h < o->hmin) h = o->hmin;
        if (stop) break;
        if (o->stop_attitude && st->peak > o->att_limit) { status = 1; break; }
        if (o->stop_slack && st->min_ten <= 0) { status = 6; break; }
        if (st->nrows >= Kmax && t < T - teps) { status = 4; break; }
        if (landing && t < T - teps) { /* an event: apply the segments that start now, then restart */
            while (seg + 1 < nseg && fabs(t - tseg[seg + 1]) <= 1e-9 * fmax(1.0, fabs(t))) {
                seg++;
                x.c = cseg + (size_t)seg * nc;
                if (reset && reset[seg]) for (int i = reset_lo; i < reset_hi; i++) y[i] = 0.0;
            }
            if (implicit) { eval_jac(&x, t, y, J, dfdt, kk[0]); need_lu = 1; first = 1; jac_age = 0; }
            else { eval_f(&x, t, y, kk[0]); facold = 1e-4; }
        }
    }
    /* a run that stopped before T: one more row at the time it stopped (not-a-number state if it diverged) */
    if (status != 0 && status != 7 && status != 4 && st->nrows < Kmax) {
        double *row = o->outputs ? rows + (size_t)st->nrows * m->nout : obuf2;
        if (status == 2) {
            for (int i = 0; i < n; i++) smp[i] = NAN;
            for (int i = 0; i < m->nout; i++) row[i] = NAN;
        } else {
            memcpy(smp, y, (size_t)n * sizeof(double));
            eval_out(&x, t, y, row);
        }
        write_traj(m, traj + (size_t)st->nrows * ntr, smp, t, st);
        st->nrows++;
    }
    st->t_end = t;
    st->h_last = h;
    st->status = status;
    st->nfev = x.nfev; st->njev = x.njev; st->nout = x.nout;
    ctx_close(&x);
    free(buf); free(piv);
    clock_gettime(CLOCK_MONOTONIC, &ts1);
    st->seconds = (double)(ts1.tv_sec - ts0.tv_sec) + 1e-9 * (double)(ts1.tv_nsec - ts0.tv_nsec);
    return status;
}

/* the cost of one call of f (which 0), out (1) or jac (2) [ns], averaged over reps calls at one point */
double tuv_call_ns(const Model *m, int which, const double *s, double t, const double *pp, const double *pc,
                   const double *c, const double *e, long long reps) {
    Ctx x;
    ctx_open(&x, m, pp, pc, c, e);
    int n = m->ns;
    double *o = calloc((size_t)n * n + 2 * (size_t)n + (size_t)m->nout + 8, sizeof(double));
    double *ss = calloc((size_t)n, sizeof(double));
    memcpy(ss, s, (size_t)n * sizeof(double));
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long long r = 0; r < reps; r++) {
        ss[0] += 1e-15; /* a new point every call */
        if (which == 0) eval_f(&x, t, ss, o);
        else if (which == 1) eval_out(&x, t, ss, o);
        else eval_jac(&x, t, ss, o, o + (size_t)n * n, o + (size_t)n * n + n);
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    ctx_close(&x);
    free(o); free(ss);
    return ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / (double)reps;
}

/* the nodes of a sum of harmonics z(t) = sum_k a_k cos(w_k t + phi_k) at t0 + j dt, j < K: out (K x 3) =
   (z, dz/dt, d2z/dt2), each harmonic advanced by a rotation from node to node (one complex product per
   harmonic and node instead of a cos and a sin: 200 harmonics on 5000 nodes in ~2 ms; the rotation's
   rounding error grows like j eps, ~1e-12 after 10^4 nodes). Four harmonics go through the nodes together:
   their rotations are independent chains the processor overlaps (one harmonic at a time waited on its own
   rotation's latency at every node), and each node's sums still take the harmonics in the order k = 0, 1, ...,
   so the nodes are bit for bit those of one harmonic at a time. */
void tuv_harmonic_nodes(int nh, const double *a, const double *w, const double *phi, double t0, double dt, long long K,
                        double *out) {
    enum { G = 4 };
    memset(out, 0, (size_t)K * 3 * sizeof(double));
    int k = 0;
    for (; k + G <= nh; k += G) {
        double c[G], s[G], rc[G], rs[G], ak[G], aw[G], aww[G];
        for (int g = 0; g < G; g++) {
            const int q = k + g;
            c[g] = cos(w[q] * t0 + phi[q]); s[g] = sin(w[q] * t0 + phi[q]);
            rc[g] = cos(w[q] * dt); rs[g] = sin(w[q] * dt);
            ak[g] = a[q]; aw[g] = a[q] * w[q]; aww[g] = a[q] * w[q] * w[q];
        }
        for (long long j = 0; j < K; j++) {
            double *o = out + 3 * j, o0 = o[0], o1 = o[1], o2 = o[2];
            _Pragma("GCC unroll 4") for (int g = 0; g < G; g++) {
                o0 += ak[g] * c[g]; o1 -= aw[g] * s[g]; o2 -= aww[g] * c[g];
                double cn = c[g] * rc[g] - s[g] * rs[g];
                s[g] = s[g] * rc[g] + c[g] * rs[g];
                c[g] = cn;
            }
            o[0] = o0; o[1] = o1; o[2] = o2;
        }
    }
    for (; k < nh; k++) {
        double c = cos(w[k] * t0 + phi[k]), s = sin(w[k] * t0 + phi[k]);
        double rc = cos(w[k] * dt), rs = sin(w[k] * dt), ak = a[k], aw = a[k] * w[k], aww = a[k] * w[k] * w[k];
        for (long long j = 0; j < K; j++) {
            double *o = out + 3 * j;
            o[0] += ak * c; o[1] -= aw * s; o[2] -= aww * c;
            double cn = c * rc - s * rs;
            s = s * rc + c * rs;
            c = cn;
        }
    }
}
