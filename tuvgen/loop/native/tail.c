/* The linear tail of a study's run in one C call (tuvgen.loop.tail: the numpy version is the reference and the
 * fallback; this is the same algorithm, step for step).
 *
 * Why (issue 24): the tail runs once per run of a study (Table 5.1: ~7 800 tails); in numpy each of its ~20 calls
 * on 8 x 8 matrices costs 5-40 us of overhead and holds the GIL against the other thread's runs. Here it is one
 * foreign call (ctypes releases the GIL): Newton on the loop's compiled Jacobian, LAPACK's dgeev for the
 * eigenbasis, zgesv for its inverse, the input check on the grid and s(T).
 *
 * LAPACK comes as function pointers (scipy.linalg.cython_lapack's, the library numpy and scipy already load), so
 * this file needs no link flags. The loop's functions are CasADi-generated C (int f(const double **arg, double
 * **res, long long *iw, double *w, int mem)), by pointer with their work sizes.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef long long cint;
typedef int (*casadi_fn)(const double **arg, double **res, cint *iw, double *w, int mem);
typedef void (*dgesv_t)(int *n, int *nrhs, double *a, int *lda, int *ipiv, double *b, int *ldb, int *info);
typedef void (*dgeev_t)(char *jobvl, char *jobvr, int *n, double *a, int *lda, double *wr, double *wi, double *vl,
                        int *ldvl, double *vr, int *ldvr, double *work, int *lwork, int *info);
typedef void (*zgesv_t)(int *n, int *nrhs, double complex *a, int *lda, int *ipiv, double complex *b, int *ldb,
                        int *info);

typedef struct {
    void *jac;      /* jac(s, t, pp, pc, c, e, de) -> (J (ns, ns) column-major, df/dt (ns), sdot (ns)) */
    cint jac_sz[4]; /* its sz_arg, sz_res, sz_iw, sz_w */
    void *du;       /* du(s, t, pp, pc, c, e) -> (du/ds (nu, ns) column-major, u (nu)) */
    cint du_sz[4];
    void *dgesv, *dgeev, *zgesv;
    int ns, nx, nu;
} tuv_tail_model;

/* Outcomes: the numpy version's returns, and where it would decide otherwise than here (ask it) */
enum { TAIL_OK = 0, TAIL_NEWTON = 1, TAIL_FAR = 2, TAIL_UNSTABLE = 3, TAIL_DEFECTIVE = 4, TAIL_INPUT = 5,
       TAIL_ASK_NUMPY = 6, TAIL_ERROR = -1 };

#define NS_MAX 32

static int call(void *fn, const cint *sz, const double **args, int nin, double **outs, int nout) {
    const double *arg[32];
    double *res[32];
    if (sz[0] > 32 || sz[1] > 32) return -1;
    cint *iw = sz[2] > 0 ? malloc(sizeof(cint) * sz[2]) : NULL;
    double *w = malloc(sizeof(double) * (sz[3] > 0 ? sz[3] : 1));
    if ((sz[2] > 0 && !iw) || !w) { free(iw); free(w); return -1; }
    for (int i = 0; i < sz[0]; i++) arg[i] = i < nin ? args[i] : NULL;
    for (int i = 0; i < sz[1]; i++) res[i] = i < nout ? outs[i] : NULL;
    int r = ((casadi_fn)fn)(arg, res, iw, w, 0);
    free(iw);
    free(w);
    return r;
}

/* The tail from s (ns) at t [s] to T (taus: the grid of T - t, ntau points, the last T - t): s_T, s_eq (ns).
 * radius: the plant's equilibrium must lie within it of s (10 PREDICT_RADIUS); lim: |u| on the grid (0.9 u_limit);
 * cond_max: the eigenbasis's 2-norm condition number that counts as near-defective, decided here by the 1-norm
 * bound (cond_1 / ns <= cond_2 <= ns cond_1) or handed back (TAIL_ASK_NUMPY) where the bound cannot decide. */
int tuv_tail(const tuv_tail_model *m, const double *s, double t, const double *pp, const double *pc,
             const double *c, const double *e, const double *de, double radius, double lim, double cond_max,
             const double *taus, int ntau, double *s_T, double *s_eq) {
    int ns = m->ns, nu = m->nu, one = 1, info = 0;
    if (ns < 1 || ns > NS_MAX || nu < 1 || nu > NS_MAX) return TAIL_ERROR;
    double J[NS_MAX * NS_MAX], A[NS_MAX * NS_MAX], dfdt[NS_MAX], f[NS_MAX], se[NS_MAX];
    int ipiv[NS_MAX];
    memcpy(se, s, sizeof(double) * ns);
    const double *jargs[7] = {se, &t, pp, pc, c, e, de};
    double *jouts[3] = {J, dfdt, f};
    int converged = 0;
    for (int it = 0; it < 10; it++) {
        if (call(m->jac, m->jac_sz, jargs, 7, jouts, 3) != 0) return TAIL_ERROR;
        double fmax = 0.0;
        int nan = 0;
        for (int i = 0; i < ns; i++) {
            double a = fabs(f[i]);
            if (a != a) nan = 1;
            else if (a > fmax) fmax = a;
        }
        if (!nan && fmax < 1e-9) { converged = 1; break; }  /* numpy: max|f| < 1e-9 (NaN: not converged) */
        memcpy(A, J, sizeof(double) * ns * ns);
        double dx[NS_MAX];
        memcpy(dx, f, sizeof(double) * ns);
        ((dgesv_t)m->dgesv)(&ns, &one, A, &ns, ipiv, dx, &ns, &info);
        if (info > 0) return TAIL_NEWTON;  /* a singular Jacobian (numpy's LinAlgError) */
        if (info < 0) return TAIL_ERROR;
        for (int i = 0; i < ns; i++) se[i] -= dx[i];
    }
    if (!converged) return TAIL_NEWTON;
    for (int i = 0; i < ns * ns; i++)
        if (!isfinite(J[i])) return TAIL_ASK_NUMPY;  /* numpy's eig refuses it (an error there, not a decision) */
    double far = 0.0;
    for (int i = 0; i < m->nx; i++) {
        double d = fabs(se[i] - s[i]);
        if (d != d || d > far) far = d;  /* NaN propagates as in numpy's max */
        if (d != d) break;
    }
    if (!(far <= radius)) return far != far ? TAIL_ASK_NUMPY : TAIL_FAR;
    /* the eigenbasis: dgeev as numpy.linalg.eig calls it (no left vectors), pairs into complex columns */
    double wr[NS_MAX], wi[NS_MAX], vr[NS_MAX * NS_MAX], dummy[1], work[NS_MAX * 34];
    int lwork = NS_MAX * 34;
    char jl = 'N', jv = 'V';
    memcpy(A, J, sizeof(double) * ns * ns);
    ((dgeev_t)m->dgeev)(&jl, &jv, &ns, A, &ns, wr, wi, dummy, &one, vr, &ns, work, &lwork, &info);
    if (info != 0) return TAIL_ASK_NUMPY;  /* numpy raises there */
    double remax = -INFINITY;
    for (int i = 0; i < ns; i++) {
        if (wr[i] != wr[i]) { remax = NAN; break; }
        if (wr[i] > remax) remax = wr[i];
    }
    if (remax != remax) return TAIL_ASK_NUMPY;
    if (remax >= 0) return TAIL_UNSTABLE;
    double complex lam[NS_MAX], V[NS_MAX * NS_MAX], B[NS_MAX * (NS_MAX + 1)];
    for (int j = 0; j < ns; j++) {
        lam[j] = wr[j] + I * wi[j];
        if (wi[j] == 0.0) {
            for (int i = 0; i < ns; i++) V[i + ns * j] = vr[i + ns * j];
        } else if (wi[j] > 0 && j + 1 < ns) {  /* LAPACK: columns j, j+1 are the real and imaginary parts */
            lam[j + 1] = wr[j + 1] + I * wi[j + 1];
            for (int i = 0; i < ns; i++) {
                V[i + ns * j] = vr[i + ns * j] + I * vr[i + ns * (j + 1)];
                V[i + ns * (j + 1)] = vr[i + ns * j] - I * vr[i + ns * (j + 1)];
            }
            j++;
        } else {
            return TAIL_ASK_NUMPY;
        }
    }
    /* V's inverse (zgesv on the identity, as numpy.linalg.inv) */
    double complex Vf[NS_MAX * NS_MAX];
    memcpy(Vf, V, sizeof(double complex) * ns * ns);
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++) B[i + ns * j] = i == j ? 1.0 : 0.0;
    ((zgesv_t)m->zgesv)(&ns, &ns, Vf, &ns, ipiv, B, &ns, &info);
    if (info > 0) return TAIL_DEFECTIVE;  /* a singular basis */
    if (info < 0) return TAIL_ERROR;
    double n1 = 0.0, n1i = 0.0;
    for (int j = 0; j < ns; j++) {
        double cv = 0.0, ci = 0.0;
        for (int i = 0; i < ns; i++) {
            cv += cabs(V[i + ns * j]);
            ci += cabs(B[i + ns * j]);
        }
        if (cv > n1) n1 = cv;
        if (ci > n1i) n1i = ci;
        if (cv != cv || ci != ci) return TAIL_DEFECTIVE;
    }
    double c1 = n1 * n1i;
    if (!isfinite(c1)) return TAIL_DEFECTIVE;
    if (!(c1 * ns < cond_max)) {
        if (c1 >= cond_max * ns) return TAIL_DEFECTIVE;
        return TAIL_ASK_NUMPY;  /* the bound cannot decide: numpy's SVD does */
    }
    /* the modal coordinates a = V^-1 (s - s_eq); du/ds and u at s_eq */
    double complex a[NS_MAX];
    for (int i = 0; i < ns; i++) {
        double complex acc = 0.0;
        for (int k = 0; k < ns; k++) acc += B[i + ns * k] * (s[k] - se[k]);
        a[i] = acc;
    }
    double Du[NS_MAX * NS_MAX], ueq[NS_MAX];
    const double *dargs[6] = {se, &t, pp, pc, c, e};
    double *douts[2] = {Du, ueq};
    if (call(m->du, m->du_sz, dargs, 6, douts, 2) != 0) return TAIL_ERROR;
    /* the input along the prediction on the grid: u_eq + Du Re(V (exp(lam tau) a)) */
    double dsr[NS_MAX];
    for (int k = 0; k < ntau; k++) {
        double complex z[NS_MAX];
        for (int j = 0; j < ns; j++) z[j] = cexp(lam[j] * taus[k]) * a[j];
        for (int i = 0; i < ns; i++) {
            double complex acc = 0.0;
            for (int j = 0; j < ns; j++) acc += z[j] * V[i + ns * j];
            dsr[i] = creal(acc);
        }
        for (int r = 0; r < nu; r++) {
            double u = ueq[r];
            for (int i = 0; i < ns; i++) u += dsr[i] * Du[r + nu * i];
            if (!(fabs(u) <= lim)) return u != u ? TAIL_ASK_NUMPY : TAIL_INPUT;
        }
    }
    for (int i = 0; i < ns; i++) {  /* x(T): the grid's last point is T - t */
        s_T[i] = se[i] + dsr[i];
        s_eq[i] = se[i];
    }
    return TAIL_OK;
}
