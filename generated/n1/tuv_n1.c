/* GENERATED FILE: do NOT edit by hand.
 * Model functions of the tuvgen towed-underwater-vehicle model, n = 1 cable segments.
 * Generator: derive/emit.py (tuvgen generator 1); inputs: derive/lagrange.py, derive/to_casadi.py, derive/emit.py, tuvgen/data/parameters.toml; options aoa=atan, cable=dissertation,lumped.
 * SymPy 1.14.0, CasADi 3.8.2.
 * Regenerate with: make derive N=1
 * State x = (x_1..x_n, x_{n+1}, xd_1..xd_{n+1}) [rad, rad/s]; u = (u1, u2) [rad];
 * p in the order of tuvgen/data/parameters.toml (listed in manifest.json beside this file).
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) tuv_n1_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void tuv_n1_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int tuv_n1_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int tuv_n1_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {4, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {40, 1, 1};
static const casadi_int casadi_s3[3] = {2, 2, 1};
static const casadi_int casadi_s4[3] = {1, 1, 1};
static const casadi_int casadi_s5[3] = {3, 1, 1};

/* tuv_n1_ode:(x[4],u[2],p[40])->(xdot[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49;
  a00=arg[0]? arg[0][2] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[2]? arg[2][9] : 0;
  a03=arg[2]? arg[2][0] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][0] : 0;
  a06=sin(a05);
  a04=(a04*a06);
  a07=casadi_sq(a03);
  a08=arg[2]? arg[2][31] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a10=(a08*a09);
  a11=arg[2]? arg[2][3] : 0;
  a10=(a10-a11);
  a10=(a07*a10);
  a10=(a10*a06);
  a04=(a04-a10);
  a10=(a03*a08);
  a11=arg[2]? arg[2][4] : 0;
  a10=(a10*a11);
  a10=(a10*a06);
  a04=(a04-a10);
  a05=cos(a05);
  a10=(a03*a05);
  a12=arg[0]? arg[0][1] : 0;
  a13=sin(a12);
  a10=(a10*a13);
  a12=cos(a12);
  a14=(a03*a12);
  a14=(a14*a06);
  a10=(a10-a14);
  a14=(a00*a10);
  a15=(a03*a12);
  a15=(a15*a06);
  a16=(a03*a05);
  a16=(a16*a13);
  a15=(a15-a16);
  a15=(a01*a15);
  a14=(a14+a15);
  a15=arg[2]? arg[2][11] : 0;
  a16=arg[2]? arg[2][7] : 0;
  a17=(a11*a16);
  a18=(a15+a17);
  a19=(a01*a18);
  a20=arg[2]? arg[2][10] : 0;
  a20=(a20+a11);
  a21=arg[2]? arg[2][33] : 0;
  a22=arg[2]? arg[2][35] : 0;
  a23=(a21-a22);
  a24=(a03*a00);
  a24=(a24*a05);
  a23=(a23+a24);
  a25=arg[2]? arg[2][15] : 0;
  a26=(a25*a01);
  a26=(a26*a12);
  a23=(a23+a26);
  a27=(a23*a12);
  a28=arg[2]? arg[2][38] : 0;
  a29=(a03*a00);
  a29=(a29*a06);
  a30=(a28-a29);
  a31=(a25*a01);
  a31=(a31*a13);
  a30=(a30-a31);
  a31=(a30*a13);
  a32=(a27-a31);
  a32=(a20*a32);
  a19=(a19+a32);
  a14=(a14*a19);
  a32=(a03*a05);
  a32=(a32*a12);
  a33=(a03*a06);
  a33=(a33*a13);
  a32=(a32+a33);
  a33=(a01*a32);
  a34=(a03*a05);
  a34=(a34*a12);
  a35=(a03*a06);
  a35=(a35*a13);
  a34=(a34+a35);
  a34=(a00*a34);
  a33=(a33-a34);
  a34=arg[2]? arg[2][13] : 0;
  a35=arg[2]? arg[2][6] : 0;
  a36=(a11*a35);
  a34=(a34-a36);
  a36=(a01*a34);
  a37=arg[2]? arg[2][12] : 0;
  a37=(a37+a11);
  a38=(a30*a12);
  a39=(a23*a13);
  a39=(a38+a39);
  a39=(a37*a39);
  a36=(a36+a39);
  a33=(a33*a36);
  a14=(a14+a33);
  a33=(a03*a00);
  a33=(a33*a05);
  a33=(a33*a13);
  a39=(a03*a00);
  a39=(a39*a12);
  a39=(a39*a06);
  a33=(a33-a39);
  a39=(a19*a33);
  a14=(a14-a39);
  a39=(a03*a00);
  a39=(a39*a05);
  a39=(a39*a12);
  a40=(a03*a00);
  a40=(a40*a06);
  a40=(a40*a13);
  a39=(a39+a40);
  a40=(a36*a39);
  a14=(a14+a40);
  a40=arg[2]? arg[2][2] : 0;
  a40=(a40+a09);
  a09=(a03*a40);
  a41=arg[2]? arg[2][34] : 0;
  a42=casadi_sq(a00);
  a43=(a03*a42);
  a43=(a43*a06);
  a43=(a41-a43);
  a43=(a03*a43);
  a43=(a43*a05);
  a44=arg[2]? arg[2][39] : 0;
  a42=(a03*a42);
  a42=(a42*a05);
  a42=(a44-a42);
  a42=(a03*a42);
  a42=(a42*a06);
  a43=(a43-a42);
  a09=(a09*a43);
  a14=(a14+a09);
  a09=(a20*a32);
  a43=(a41*a12);
  a33=(a00*a33);
  a43=(a43+a33);
  a30=(a30*a12);
  a23=(a23*a13);
  a30=(a30+a23);
  a23=(a01*a30);
  a43=(a43-a23);
  a23=(a44*a13);
  a43=(a43-a23);
  a09=(a09*a43);
  a14=(a14+a09);
  a09=(a37*a10);
  a41=(a41*a13);
  a00=(a00*a39);
  a41=(a41-a00);
  a27=(a27-a31);
  a00=(a25*a01);
  a39=casadi_sq(a12);
  a00=(a00*a39);
  a27=(a27-a00);
  a00=(a25*a01);
  a39=casadi_sq(a13);
  a00=(a00*a39);
  a27=(a27-a00);
  a00=(a01*a27);
  a41=(a41+a00);
  a44=(a44*a12);
  a41=(a41+a44);
  a09=(a09*a41);
  a14=(a14+a09);
  a04=(a04-a14);
  a14=casadi_sq(a32);
  a14=(a14*a20);
  a09=casadi_sq(a10);
  a09=(a09*a37);
  a14=(a14+a09);
  a40=(a03*a40);
  a40=(a40*a07);
  a14=(a14+a40);
  a40=(a04/a14);
  a10=(a34*a10);
  a15=(a15+a17);
  a17=(a20*a25);
  a15=(a15+a17);
  a32=(a32*a15);
  a10=(a10+a32);
  a10=(a10/a14);
  a32=(a25*a13);
  a17=arg[2]? arg[2][8] : 0;
  a17=(a17*a12);
  a17=(a32+a17);
  a02=(a02*a17);
  a08=(a08*a11);
  a35=(a35*a12);
  a32=(a32+a35);
  a16=(a16*a13);
  a32=(a32+a16);
  a08=(a08*a32);
  a02=(a02-a08);
  a08=(a18*a43);
  a34=(a34*a41);
  a08=(a08+a34);
  a19=(a19*a30);
  a08=(a08+a19);
  a36=(a36*a27);
  a08=(a08-a36);
  a20=(a20*a25);
  a20=(a20*a43);
  a08=(a08+a20);
  a02=(a02-a08);
  a04=(a10*a04);
  a02=(a02-a04);
  a04=arg[2]? arg[2][5] : 0;
  a08=arg[2]? arg[2][14] : 0;
  a04=(a04+a08);
  a18=(a18*a25);
  a04=(a04+a18);
  a15=(a25*a15);
  a04=(a04+a15);
  a15=casadi_sq(a10);
  a15=(a15*a14);
  a04=(a04-a15);
  a02=(a02/a04);
  a15=(a10*a02);
  a40=(a40-a15);
  a15=arg[2]? arg[2][24] : 0;
  a18=(a21-a22);
  a08=arg[2]? arg[2][36] : 0;
  a20=arg[2]? arg[2][37] : 0;
  a43=(a03*a05);
  a36=(a20+a43);
  a27=(a25*a12);
  a36=(a36+a27);
  a36=(a08*a36);
  a18=(a18-a36);
  a18=(a18+a24);
  a18=(a18+a26);
  a26=(a18*a13);
  a38=(a38+a26);
  a26=casadi_sq(a38);
  a18=(a18*a12);
  a18=(a18-a31);
  a31=casadi_sq(a18);
  a31=(a26+a31);
  a36=(a15*a31);
  a19=1.;
  a30=casadi_sq(a18);
  a26=(a26/a30);
  a26=(a19+a26);
  a26=sqrt(a26);
  a30=(1./a26);
  a34=(a30/a18);
  a34=(a34*a38);
  a34=(a34*a12);
  a41=(a13/a26);
  a34=(a34-a41);
  a36=(a36*a34);
  a41=arg[2]? arg[2][25] : 0;
  a32=arg[1]? arg[1][0] : 0;
  a41=(a41+a32);
  a32=(a38/a18);
  a32=atan(a32);
  a41=(a41+a32);
  a36=(a36*a41);
  a16=arg[2]? arg[2][23] : 0;
  a35=arg[2]? arg[2][22] : 0;
  a11=casadi_sq(a41);
  a35=(a35*a11);
  a16=(a16+a35);
  a35=(a16*a31);
  a11=(a12/a26);
  a17=(a30/a18);
  a17=(a17*a38);
  a17=(a17*a13);
  a11=(a11+a17);
  a35=(a35*a11);
  a36=(a36-a35);
  a35=(a03*a36);
  a35=(a35*a05);
  a17=arg[2]? arg[2][28] : 0;
  a09=arg[1]? arg[1][1] : 0;
  a37=arg[2]? arg[2][16] : 0;
  a44=(a37*a12);
  a00=(a25*a13);
  a44=(a44-a00);
  a39=(a01*a44);
  a39=(a28+a39);
  a39=(a39-a29);
  a23=(a39*a12);
  a33=(a21-a22);
  a37=(a37*a13);
  a42=(a37+a27);
  a01=(a01*a42);
  a33=(a33+a01);
  a01=(a20+a43);
  a01=(a01+a37);
  a01=(a01+a27);
  a01=(a08*a01);
  a33=(a33-a01);
  a33=(a33+a24);
  a01=(a33*a13);
  a23=(a23+a01);
  a33=(a33*a12);
  a39=(a39*a13);
  a33=(a33-a39);
  a39=(a23/a33);
  a39=atan(a39);
  a09=(a09+a39);
  a39=(a17*a09);
  a01=casadi_sq(a23);
  a37=casadi_sq(a33);
  a37=(a01+a37);
  a39=(a39*a37);
  a45=casadi_sq(a33);
  a01=(a01/a45);
  a01=(a19+a01);
  a01=sqrt(a01);
  a45=(1./a01);
  a46=(a45/a33);
  a46=(a46*a23);
  a46=(a46*a12);
  a47=(a13/a01);
  a46=(a46-a47);
  a39=(a39*a46);
  a46=arg[2]? arg[2][27] : 0;
  a47=arg[2]? arg[2][26] : 0;
  a48=casadi_sq(a09);
  a47=(a47*a48);
  a46=(a46+a47);
  a47=(a46*a37);
  a48=(a12/a01);
  a49=(a45/a33);
  a49=(a49*a23);
  a49=(a49*a13);
  a48=(a48+a49);
  a47=(a47*a48);
  a39=(a39-a47);
  a47=(a03*a39);
  a47=(a47*a05);
  a35=(a35+a47);
  a16=(a16*a31);
  a26=(a13/a26);
  a30=(a30/a18);
  a30=(a30*a38);
  a30=(a30*a12);
  a26=(a26-a30);
  a16=(a16*a26);
  a15=(a15*a31);
  a15=(a15*a11);
  a15=(a15*a41);
  a16=(a16-a15);
  a15=(a03*a16);
  a15=(a15*a06);
  a35=(a35-a15);
  a46=(a46*a37);
  a01=(a13/a01);
  a45=(a45/a33);
  a45=(a45*a23);
  a45=(a45*a12);
  a01=(a01-a45);
  a46=(a46*a01);
  a17=(a17*a09);
  a17=(a17*a37);
  a17=(a17*a48);
  a46=(a46-a17);
  a17=(a03*a46);
  a17=(a17*a06);
  a35=(a35-a17);
  a17=arg[2]? arg[2][18] : 0;
  a48=arg[2]? arg[2][17] : 0;
  a28=(a28-a29);
  a29=(a28*a05);
  a21=(a21-a22);
  a20=(a20+a43);
  a08=(a08*a20);
  a21=(a21-a08);
  a21=(a21+a24);
  a24=(a21*a06);
  a29=(a29+a24);
  a21=(a21*a05);
  a28=(a28*a06);
  a21=(a21-a28);
  a28=(a29/a21);
  a28=atan(a28);
  a28=casadi_sq(a28);
  a48=(a48*a28);
  a17=(a17+a48);
  a48=(a07*a17);
  a28=casadi_sq(a29);
  a24=casadi_sq(a21);
  a24=(a28+a24);
  a48=(a48*a24);
  a08=casadi_sq(a21);
  a28=(a28/a08);
  a19=(a19+a28);
  a19=sqrt(a19);
  a28=(a05/a19);
  a08=(1./a19);
  a20=(a08/a21);
  a20=(a20*a29);
  a20=(a20*a06);
  a28=(a28+a20);
  a48=(a48*a28);
  a48=(a48*a05);
  a35=(a35-a48);
  a07=(a07*a17);
  a07=(a07*a24);
  a19=(a06/a19);
  a08=(a08/a21);
  a08=(a08*a29);
  a08=(a08*a05);
  a19=(a19-a08);
  a07=(a07*a19);
  a07=(a07*a06);
  a35=(a35-a07);
  a07=arg[2]? arg[2][29] : 0;
  a19=(a07*a03);
  a19=(a19*a31);
  a19=(a19*a34);
  a19=(a19*a32);
  a19=(a19*a05);
  a35=(a35+a19);
  a03=(a07*a03);
  a03=(a03*a31);
  a03=(a03*a11);
  a03=(a03*a32);
  a03=(a03*a06);
  a35=(a35+a03);
  a14=(a35/a14);
  a44=(a44*a46);
  a42=(a42*a39);
  a44=(a44+a42);
  a36=(a25*a36);
  a36=(a36*a12);
  a44=(a44+a36);
  a25=(a25*a16);
  a25=(a25*a13);
  a44=(a44-a25);
  a25=(a07*a31);
  a16=arg[2]? arg[2][30] : 0;
  a13=(a16*a13);
  a27=(a27-a13);
  a25=(a25*a27);
  a25=(a25*a34);
  a25=(a25*a32);
  a44=(a44+a25);
  a07=(a07*a31);
  a16=(a16*a12);
  a16=(a16+a00);
  a07=(a07*a16);
  a07=(a07*a11);
  a07=(a07*a32);
  a44=(a44+a07);
  a35=(a10*a35);
  a44=(a44-a35);
  a44=(a44/a04);
  a10=(a10*a44);
  a14=(a14-a10);
  a40=(a40+a14);
  if (res[0]!=0) res[0][2]=a40;
  a02=(a02+a44);
  if (res[0]!=0) res[0][3]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_ode(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_ode_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_ode_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_ode_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_ode_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_ode_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_ode_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_ode_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_ode_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_ode_name_out(casadi_int i) {
  switch (i) {
    case 0: return "xdot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_ode_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_ode_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_ode_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_ode_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_eom:(x[4],u[2],p[40])->(E[2x2],F[2],tau_bg[2],tau_h[2]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=cos(a01);
  a03=(a00*a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=cos(a04);
  a03=(a03*a05);
  a01=sin(a01);
  a06=(a00*a01);
  a04=sin(a04);
  a06=(a06*a04);
  a03=(a03+a06);
  a06=casadi_sq(a03);
  a07=arg[2]? arg[2][10] : 0;
  a08=arg[2]? arg[2][4] : 0;
  a07=(a07+a08);
  a06=(a06*a07);
  a09=(a00*a02);
  a09=(a09*a04);
  a10=(a00*a05);
  a10=(a10*a01);
  a09=(a09-a10);
  a10=casadi_sq(a09);
  a11=arg[2]? arg[2][12] : 0;
  a11=(a11+a08);
  a10=(a10*a11);
  a06=(a06+a10);
  a10=arg[2]? arg[2][2] : 0;
  a12=arg[2]? arg[2][1] : 0;
  a10=(a10+a12);
  a13=(a00*a10);
  a14=casadi_sq(a00);
  a13=(a13*a14);
  a06=(a06+a13);
  if (res[0]!=0) res[0][0]=a06;
  a06=arg[2]? arg[2][13] : 0;
  a13=arg[2]? arg[2][6] : 0;
  a15=(a08*a13);
  a06=(a06-a15);
  a15=(a06*a09);
  a16=arg[2]? arg[2][11] : 0;
  a17=arg[2]? arg[2][7] : 0;
  a18=(a08*a17);
  a19=(a16+a18);
  a20=arg[2]? arg[2][15] : 0;
  a21=(a07*a20);
  a19=(a19+a21);
  a21=(a03*a19);
  a21=(a15+a21);
  if (res[0]!=0) res[0][1]=a21;
  a16=(a16+a18);
  a18=(a16*a03);
  a18=(a18+a15);
  a15=(a07*a20);
  a15=(a15*a03);
  a18=(a18+a15);
  if (res[0]!=0) res[0][2]=a18;
  a18=arg[2]? arg[2][5] : 0;
  a15=arg[2]? arg[2][14] : 0;
  a18=(a18+a15);
  a15=(a16*a20);
  a18=(a18+a15);
  a19=(a20*a19);
  a18=(a18+a19);
  if (res[0]!=0) res[0][3]=a18;
  a18=arg[0]? arg[0][2] : 0;
  a19=(a18*a09);
  a15=arg[0]? arg[0][3] : 0;
  a21=(a00*a05);
  a21=(a21*a01);
  a22=(a00*a02);
  a22=(a22*a04);
  a21=(a21-a22);
  a21=(a15*a21);
  a19=(a19+a21);
  a21=(a15*a16);
  a22=arg[2]? arg[2][33] : 0;
  a23=arg[2]? arg[2][35] : 0;
  a24=(a22-a23);
  a25=(a00*a18);
  a25=(a25*a02);
  a24=(a24+a25);
  a26=(a20*a15);
  a26=(a26*a05);
  a24=(a24+a26);
  a27=(a24*a05);
  a28=arg[2]? arg[2][38] : 0;
  a29=(a00*a18);
  a29=(a29*a01);
  a30=(a28-a29);
  a31=(a20*a15);
  a31=(a31*a04);
  a30=(a30-a31);
  a31=(a30*a04);
  a32=(a27-a31);
  a32=(a07*a32);
  a21=(a21+a32);
  a19=(a19*a21);
  a32=(a15*a03);
  a33=(a00*a02);
  a33=(a33*a05);
  a34=(a00*a01);
  a34=(a34*a04);
  a33=(a33+a34);
  a33=(a18*a33);
  a32=(a32-a33);
  a33=(a15*a06);
  a34=(a30*a05);
  a35=(a24*a04);
  a35=(a34+a35);
  a35=(a11*a35);
  a33=(a33+a35);
  a32=(a32*a33);
  a19=(a19+a32);
  a32=(a00*a18);
  a32=(a32*a02);
  a32=(a32*a04);
  a35=(a00*a18);
  a35=(a35*a05);
  a35=(a35*a01);
  a32=(a32-a35);
  a35=(a21*a32);
  a19=(a19-a35);
  a35=(a00*a18);
  a35=(a35*a02);
  a35=(a35*a05);
  a36=(a00*a18);
  a36=(a36*a01);
  a36=(a36*a04);
  a35=(a35+a36);
  a36=(a33*a35);
  a19=(a19+a36);
  a10=(a00*a10);
  a36=arg[2]? arg[2][34] : 0;
  a37=casadi_sq(a18);
  a38=(a00*a37);
  a38=(a38*a01);
  a38=(a36-a38);
  a38=(a00*a38);
  a38=(a38*a02);
  a39=arg[2]? arg[2][39] : 0;
  a37=(a00*a37);
  a37=(a37*a02);
  a37=(a39-a37);
  a37=(a00*a37);
  a37=(a37*a01);
  a38=(a38-a37);
  a10=(a10*a38);
  a19=(a19+a10);
  a03=(a07*a03);
  a10=(a36*a05);
  a32=(a18*a32);
  a10=(a10+a32);
  a30=(a30*a05);
  a24=(a24*a04);
  a30=(a30+a24);
  a24=(a15*a30);
  a10=(a10-a24);
  a24=(a39*a04);
  a10=(a10-a24);
  a03=(a03*a10);
  a19=(a19+a03);
  a11=(a11*a09);
  a36=(a36*a04);
  a18=(a18*a35);
  a36=(a36-a18);
  a27=(a27-a31);
  a18=(a20*a15);
  a35=casadi_sq(a05);
  a18=(a18*a35);
  a27=(a27-a18);
  a18=(a20*a15);
  a35=casadi_sq(a04);
  a18=(a18*a35);
  a27=(a27-a18);
  a18=(a15*a27);
  a36=(a36+a18);
  a39=(a39*a05);
  a36=(a36+a39);
  a11=(a11*a36);
  a19=(a19+a11);
  if (res[1]!=0) res[1][0]=a19;
  a16=(a16*a10);
  a06=(a06*a36);
  a16=(a16+a06);
  a21=(a21*a30);
  a16=(a16+a21);
  a33=(a33*a27);
  a16=(a16-a33);
  a07=(a07*a20);
  a07=(a07*a10);
  a16=(a16+a07);
  if (res[1]!=0) res[1][1]=a16;
  a16=arg[2]? arg[2][9] : 0;
  a07=(a16*a00);
  a07=(a07*a01);
  a10=arg[2]? arg[2][31] : 0;
  a12=(a10*a12);
  a33=arg[2]? arg[2][3] : 0;
  a12=(a12-a33);
  a12=(a14*a12);
  a12=(a12*a01);
  a07=(a07-a12);
  a12=(a00*a10);
  a12=(a12*a08);
  a12=(a12*a01);
  a07=(a07-a12);
  if (res[2]!=0) res[2][0]=a07;
  a07=(a20*a04);
  a12=arg[2]? arg[2][8] : 0;
  a12=(a12*a05);
  a12=(a07+a12);
  a16=(a16*a12);
  a10=(a10*a08);
  a13=(a13*a05);
  a07=(a07+a13);
  a17=(a17*a04);
  a07=(a07+a17);
  a10=(a10*a07);
  a16=(a16-a10);
  if (res[2]!=0) res[2][1]=a16;
  a16=arg[2]? arg[2][24] : 0;
  a10=(a22-a23);
  a07=arg[2]? arg[2][36] : 0;
  a17=arg[2]? arg[2][37] : 0;
  a13=(a00*a02);
  a08=(a17+a13);
  a12=(a20*a05);
  a08=(a08+a12);
  a08=(a07*a08);
  a10=(a10-a08);
  a10=(a10+a25);
  a10=(a10+a26);
  a26=(a10*a04);
  a34=(a34+a26);
  a26=casadi_sq(a34);
  a10=(a10*a05);
  a10=(a10-a31);
  a31=casadi_sq(a10);
  a31=(a26+a31);
  a08=(a16*a31);
  a33=1.;
  a27=casadi_sq(a10);
  a26=(a26/a27);
  a26=(a33+a26);
  a26=sqrt(a26);
  a27=(1./a26);
  a21=(a27/a10);
  a21=(a21*a34);
  a21=(a21*a05);
  a30=(a04/a26);
  a21=(a21-a30);
  a08=(a08*a21);
  a30=arg[2]? arg[2][25] : 0;
  a06=arg[1]? arg[1][0] : 0;
  a30=(a30+a06);
  a06=(a34/a10);
  a06=atan(a06);
  a30=(a30+a06);
  a08=(a08*a30);
  a36=arg[2]? arg[2][23] : 0;
  a19=arg[2]? arg[2][22] : 0;
  a11=casadi_sq(a30);
  a19=(a19*a11);
  a36=(a36+a19);
  a19=(a36*a31);
  a11=(a05/a26);
  a39=(a27/a10);
  a39=(a39*a34);
  a39=(a39*a04);
  a11=(a11+a39);
  a19=(a19*a11);
  a08=(a08-a19);
  a19=(a00*a08);
  a19=(a19*a02);
  a39=arg[2]? arg[2][28] : 0;
  a18=arg[1]? arg[1][1] : 0;
  a35=arg[2]? arg[2][16] : 0;
  a09=(a35*a05);
  a03=(a20*a04);
  a09=(a09-a03);
  a24=(a15*a09);
  a24=(a28+a24);
  a24=(a24-a29);
  a32=(a24*a05);
  a38=(a22-a23);
  a35=(a35*a04);
  a37=(a35+a12);
  a15=(a15*a37);
  a38=(a38+a15);
  a15=(a17+a13);
  a15=(a15+a35);
  a15=(a15+a12);
  a15=(a07*a15);
  a38=(a38-a15);
  a38=(a38+a25);
  a15=(a38*a04);
  a32=(a32+a15);
  a38=(a38*a05);
  a24=(a24*a04);
  a38=(a38-a24);
  a24=(a32/a38);
  a24=atan(a24);
  a18=(a18+a24);
  a24=(a39*a18);
  a15=casadi_sq(a32);
  a35=casadi_sq(a38);
  a35=(a15+a35);
  a24=(a24*a35);
  a40=casadi_sq(a38);
  a15=(a15/a40);
  a15=(a33+a15);
  a15=sqrt(a15);
  a40=(1./a15);
  a41=(a40/a38);
  a41=(a41*a32);
  a41=(a41*a05);
  a42=(a04/a15);
  a41=(a41-a42);
  a24=(a24*a41);
  a41=arg[2]? arg[2][27] : 0;
  a42=arg[2]? arg[2][26] : 0;
  a43=casadi_sq(a18);
  a42=(a42*a43);
  a41=(a41+a42);
  a42=(a41*a35);
  a43=(a05/a15);
  a44=(a40/a38);
  a44=(a44*a32);
  a44=(a44*a04);
  a43=(a43+a44);
  a42=(a42*a43);
  a24=(a24-a42);
  a42=(a00*a24);
  a42=(a42*a02);
  a19=(a19+a42);
  a36=(a36*a31);
  a26=(a04/a26);
  a27=(a27/a10);
  a27=(a27*a34);
  a27=(a27*a05);
  a26=(a26-a27);
  a36=(a36*a26);
  a16=(a16*a31);
  a16=(a16*a11);
  a16=(a16*a30);
  a36=(a36-a16);
  a16=(a00*a36);
  a16=(a16*a01);
  a19=(a19-a16);
  a41=(a41*a35);
  a15=(a04/a15);
  a40=(a40/a38);
  a40=(a40*a32);
  a40=(a40*a05);
  a15=(a15-a40);
  a41=(a41*a15);
  a39=(a39*a18);
  a39=(a39*a35);
  a39=(a39*a43);
  a41=(a41-a39);
  a39=(a00*a41);
  a39=(a39*a01);
  a19=(a19-a39);
  a39=arg[2]? arg[2][18] : 0;
  a43=arg[2]? arg[2][17] : 0;
  a28=(a28-a29);
  a29=(a28*a02);
  a22=(a22-a23);
  a17=(a17+a13);
  a07=(a07*a17);
  a22=(a22-a07);
  a22=(a22+a25);
  a25=(a22*a01);
  a29=(a29+a25);
  a22=(a22*a02);
  a28=(a28*a01);
  a22=(a22-a28);
  a28=(a29/a22);
  a28=atan(a28);
  a28=casadi_sq(a28);
  a43=(a43*a28);
  a39=(a39+a43);
  a43=(a14*a39);
  a28=casadi_sq(a29);
  a25=casadi_sq(a22);
  a25=(a28+a25);
  a43=(a43*a25);
  a07=casadi_sq(a22);
  a28=(a28/a07);
  a33=(a33+a28);
  a33=sqrt(a33);
  a28=(a02/a33);
  a07=(1./a33);
  a17=(a07/a22);
  a17=(a17*a29);
  a17=(a17*a01);
  a28=(a28+a17);
  a43=(a43*a28);
  a43=(a43*a02);
  a19=(a19-a43);
  a14=(a14*a39);
  a14=(a14*a25);
  a33=(a01/a33);
  a07=(a07/a22);
  a07=(a07*a29);
  a07=(a07*a02);
  a33=(a33-a07);
  a14=(a14*a33);
  a14=(a14*a01);
  a19=(a19-a14);
  a14=arg[2]? arg[2][29] : 0;
  a33=(a14*a00);
  a33=(a33*a31);
  a33=(a33*a21);
  a33=(a33*a06);
  a33=(a33*a02);
  a19=(a19+a33);
  a00=(a14*a00);
  a00=(a00*a31);
  a00=(a00*a11);
  a00=(a00*a06);
  a00=(a00*a01);
  a19=(a19+a00);
  if (res[3]!=0) res[3][0]=a19;
  a09=(a09*a41);
  a37=(a37*a24);
  a09=(a09+a37);
  a08=(a20*a08);
  a08=(a08*a05);
  a09=(a09+a08);
  a20=(a20*a36);
  a20=(a20*a04);
  a09=(a09-a20);
  a20=(a14*a31);
  a36=arg[2]? arg[2][30] : 0;
  a04=(a36*a04);
  a12=(a12-a04);
  a20=(a20*a12);
  a20=(a20*a21);
  a20=(a20*a06);
  a09=(a09+a20);
  a14=(a14*a31);
  a36=(a36*a05);
  a36=(a36+a03);
  a14=(a14*a36);
  a14=(a14*a11);
  a14=(a14*a06);
  a09=(a09+a14);
  if (res[3]!=0) res[3][1]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_eom(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_eom_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_eom_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_eom_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_eom_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_eom_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_eom_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_eom_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_eom_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_eom_name_out(casadi_int i) {
  switch (i) {
    case 0: return "E";
    case 1: return "F";
    case 2: return "tau_bg";
    case 3: return "tau_h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_eom_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_eom_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_eom_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_eom_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_output:(x[4],p[40])->(y[2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3;
  a0=arg[1]? arg[1][37] : 0;
  a1=arg[1]? arg[1][0] : 0;
  a2=arg[0]? arg[0][0] : 0;
  a2=cos(a2);
  a1=(a1*a2);
  a0=(a0+a1);
  a1=arg[1]? arg[1][15] : 0;
  a2=arg[0]? arg[0][1] : 0;
  a3=cos(a2);
  a1=(a1*a3);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a2;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_output(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_output_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_output_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_output_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_output_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_output_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_output_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_output_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_output_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_output_name_out(casadi_int i) {
  switch (i) {
    case 0: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_output_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_output_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_output_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_output_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_lie:(x[4],u[2],p[40])->(H[2],G[2],phi[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50;
  a00=arg[2]? arg[2][39] : 0;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[0]? arg[0][2] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a04);
  a03=(a03*a05);
  a03=(a03*a02);
  a06=arg[2]? arg[2][15] : 0;
  a07=arg[0]? arg[0][3] : 0;
  a08=(a06*a07);
  a09=arg[0]? arg[0][1] : 0;
  a10=cos(a09);
  a08=(a08*a10);
  a08=(a08*a07);
  a03=(a03+a08);
  a04=sin(a04);
  a08=(a01*a04);
  a11=arg[2]? arg[2][9] : 0;
  a12=(a11*a01);
  a12=(a12*a04);
  a13=casadi_sq(a01);
  a14=arg[2]? arg[2][31] : 0;
  a15=arg[2]? arg[2][1] : 0;
  a16=(a14*a15);
  a17=arg[2]? arg[2][3] : 0;
  a16=(a16-a17);
  a16=(a13*a16);
  a16=(a16*a04);
  a12=(a12-a16);
  a16=(a01*a14);
  a17=arg[2]? arg[2][4] : 0;
  a16=(a16*a17);
  a16=(a16*a04);
  a12=(a12-a16);
  a16=(a01*a05);
  a09=sin(a09);
  a16=(a16*a09);
  a18=(a01*a10);
  a18=(a18*a04);
  a16=(a16-a18);
  a18=(a02*a16);
  a19=(a01*a10);
  a19=(a19*a04);
  a20=(a01*a05);
  a20=(a20*a09);
  a19=(a19-a20);
  a19=(a07*a19);
  a18=(a18+a19);
  a19=arg[2]? arg[2][11] : 0;
  a20=arg[2]? arg[2][7] : 0;
  a21=(a17*a20);
  a22=(a19+a21);
  a23=(a07*a22);
  a24=arg[2]? arg[2][10] : 0;
  a24=(a24+a17);
  a25=arg[2]? arg[2][33] : 0;
  a26=arg[2]? arg[2][35] : 0;
  a27=(a25-a26);
  a28=(a01*a02);
  a28=(a28*a05);
  a27=(a27+a28);
  a29=(a06*a07);
  a29=(a29*a10);
  a27=(a27+a29);
  a30=(a27*a10);
  a31=arg[2]? arg[2][38] : 0;
  a32=(a01*a02);
  a32=(a32*a04);
  a33=(a31-a32);
  a34=(a06*a07);
  a34=(a34*a09);
  a33=(a33-a34);
  a34=(a33*a09);
  a35=(a30-a34);
  a35=(a24*a35);
  a23=(a23+a35);
  a18=(a18*a23);
  a35=(a01*a05);
  a35=(a35*a10);
  a36=(a01*a04);
  a36=(a36*a09);
  a35=(a35+a36);
  a36=(a07*a35);
  a37=(a01*a05);
  a37=(a37*a10);
  a38=(a01*a04);
  a38=(a38*a09);
  a37=(a37+a38);
  a37=(a02*a37);
  a36=(a36-a37);
  a37=arg[2]? arg[2][13] : 0;
  a38=arg[2]? arg[2][6] : 0;
  a39=(a17*a38);
  a37=(a37-a39);
  a39=(a07*a37);
  a40=arg[2]? arg[2][12] : 0;
  a40=(a40+a17);
  a41=(a33*a10);
  a42=(a27*a09);
  a42=(a41+a42);
  a42=(a40*a42);
  a39=(a39+a42);
  a36=(a36*a39);
  a18=(a18+a36);
  a36=(a01*a02);
  a36=(a36*a05);
  a36=(a36*a09);
  a42=(a01*a02);
  a42=(a42*a10);
  a42=(a42*a04);
  a36=(a36-a42);
  a42=(a23*a36);
  a18=(a18-a42);
  a42=(a01*a02);
  a42=(a42*a05);
  a42=(a42*a10);
  a43=(a01*a02);
  a43=(a43*a04);
  a43=(a43*a09);
  a42=(a42+a43);
  a43=(a39*a42);
  a18=(a18+a43);
  a43=arg[2]? arg[2][2] : 0;
  a43=(a43+a15);
  a15=(a01*a43);
  a44=arg[2]? arg[2][34] : 0;
  a45=casadi_sq(a02);
  a46=(a01*a45);
  a46=(a46*a04);
  a46=(a44-a46);
  a46=(a01*a46);
  a46=(a46*a05);
  a45=(a01*a45);
  a45=(a45*a05);
  a45=(a00-a45);
  a45=(a01*a45);
  a45=(a45*a04);
  a46=(a46-a45);
  a15=(a15*a46);
  a18=(a18+a15);
  a15=(a24*a35);
  a46=(a44*a10);
  a36=(a02*a36);
  a46=(a46+a36);
  a33=(a33*a10);
  a27=(a27*a09);
  a33=(a33+a27);
  a27=(a07*a33);
  a46=(a46-a27);
  a27=(a00*a09);
  a46=(a46-a27);
  a15=(a15*a46);
  a18=(a18+a15);
  a15=(a40*a16);
  a44=(a44*a09);
  a02=(a02*a42);
  a44=(a44-a02);
  a30=(a30-a34);
  a02=(a06*a07);
  a42=casadi_sq(a10);
  a02=(a02*a42);
  a30=(a30-a02);
  a02=(a06*a07);
  a42=casadi_sq(a09);
  a02=(a02*a42);
  a30=(a30-a02);
  a02=(a07*a30);
  a44=(a44+a02);
  a02=(a00*a10);
  a44=(a44+a02);
  a15=(a15*a44);
  a18=(a18+a15);
  a12=(a12-a18);
  a18=casadi_sq(a35);
  a18=(a18*a24);
  a15=casadi_sq(a16);
  a15=(a15*a40);
  a18=(a18+a15);
  a43=(a01*a43);
  a43=(a43*a13);
  a18=(a18+a43);
  a43=(a12/a18);
  a16=(a37*a16);
  a19=(a19+a21);
  a21=(a24*a06);
  a19=(a19+a21);
  a35=(a35*a19);
  a16=(a16+a35);
  a16=(a16/a18);
  a35=(a06*a09);
  a21=arg[2]? arg[2][8] : 0;
  a21=(a21*a10);
  a21=(a35+a21);
  a11=(a11*a21);
  a14=(a14*a17);
  a38=(a38*a10);
  a35=(a35+a38);
  a20=(a20*a09);
  a35=(a35+a20);
  a14=(a14*a35);
  a11=(a11-a14);
  a14=(a22*a46);
  a37=(a37*a44);
  a14=(a14+a37);
  a23=(a23*a33);
  a14=(a14+a23);
  a39=(a39*a30);
  a14=(a14-a39);
  a24=(a24*a06);
  a24=(a24*a46);
  a14=(a14+a24);
  a11=(a11-a14);
  a12=(a16*a12);
  a11=(a11-a12);
  a12=arg[2]? arg[2][5] : 0;
  a14=arg[2]? arg[2][14] : 0;
  a12=(a12+a14);
  a22=(a22*a06);
  a12=(a12+a22);
  a19=(a06*a19);
  a12=(a12+a19);
  a19=casadi_sq(a16);
  a19=(a19*a18);
  a12=(a12-a19);
  a11=(a11/a12);
  a19=(a16*a11);
  a43=(a43-a19);
  a43=(a08*a43);
  a19=(a06*a09);
  a22=(a19*a11);
  a43=(a43+a22);
  a03=(a03+a43);
  a00=(a00-a03);
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a11;
  a03=arg[2]? arg[2][24] : 0;
  a43=(a25-a26);
  a22=arg[2]? arg[2][36] : 0;
  a14=arg[2]? arg[2][37] : 0;
  a24=(a01*a05);
  a46=(a14+a24);
  a39=(a06*a10);
  a46=(a46+a39);
  a46=(a22*a46);
  a43=(a43-a46);
  a43=(a43+a28);
  a43=(a43+a29);
  a29=(a43*a09);
  a41=(a41+a29);
  a29=casadi_sq(a41);
  a43=(a43*a10);
  a43=(a43-a34);
  a34=casadi_sq(a43);
  a34=(a29+a34);
  a46=(a03*a34);
  a30=1.;
  a23=casadi_sq(a43);
  a29=(a29/a23);
  a29=(a30+a29);
  a29=sqrt(a29);
  a23=(1./a29);
  a33=(a23/a43);
  a33=(a33*a41);
  a33=(a33*a10);
  a37=(a09/a29);
  a33=(a33-a37);
  a46=(a46*a33);
  a37=arg[2]? arg[2][25] : 0;
  a44=arg[1]? arg[1][0] : 0;
  a37=(a37+a44);
  a44=(a41/a43);
  a44=atan(a44);
  a37=(a37+a44);
  a46=(a46*a37);
  a35=arg[2]? arg[2][23] : 0;
  a20=arg[2]? arg[2][22] : 0;
  a38=casadi_sq(a37);
  a20=(a20*a38);
  a35=(a35+a20);
  a20=(a35*a34);
  a38=(a10/a29);
  a17=(a23/a43);
  a17=(a17*a41);
  a17=(a17*a09);
  a38=(a38+a17);
  a20=(a20*a38);
  a46=(a46-a20);
  a20=(a01*a46);
  a20=(a20*a05);
  a17=arg[2]? arg[2][28] : 0;
  a21=arg[1]? arg[1][1] : 0;
  a15=arg[2]? arg[2][16] : 0;
  a40=(a15*a10);
  a40=(a40-a19);
  a02=(a07*a40);
  a02=(a31+a02);
  a02=(a02-a32);
  a42=(a02*a10);
  a27=(a25-a26);
  a15=(a15*a09);
  a36=(a15+a39);
  a07=(a07*a36);
  a27=(a27+a07);
  a07=(a14+a24);
  a07=(a07+a15);
  a07=(a07+a39);
  a07=(a22*a07);
  a27=(a27-a07);
  a27=(a27+a28);
  a07=(a27*a09);
  a42=(a42+a07);
  a27=(a27*a10);
  a02=(a02*a09);
  a27=(a27-a02);
  a02=(a42/a27);
  a02=atan(a02);
  a21=(a21+a02);
  a02=(a17*a21);
  a07=casadi_sq(a42);
  a15=casadi_sq(a27);
  a15=(a07+a15);
  a02=(a02*a15);
  a45=casadi_sq(a27);
  a07=(a07/a45);
  a07=(a30+a07);
  a07=sqrt(a07);
  a45=(1./a07);
  a47=(a45/a27);
  a47=(a47*a42);
  a47=(a47*a10);
  a48=(a09/a07);
  a47=(a47-a48);
  a02=(a02*a47);
  a47=arg[2]? arg[2][27] : 0;
  a48=arg[2]? arg[2][26] : 0;
  a49=casadi_sq(a21);
  a48=(a48*a49);
  a47=(a47+a48);
  a48=(a47*a15);
  a49=(a10/a07);
  a50=(a45/a27);
  a50=(a50*a42);
  a50=(a50*a09);
  a49=(a49+a50);
  a48=(a48*a49);
  a02=(a02-a48);
  a48=(a01*a02);
  a48=(a48*a05);
  a20=(a20+a48);
  a35=(a35*a34);
  a29=(a09/a29);
  a23=(a23/a43);
  a23=(a23*a41);
  a23=(a23*a10);
  a29=(a29-a23);
  a35=(a35*a29);
  a03=(a03*a34);
  a03=(a03*a38);
  a03=(a03*a37);
  a35=(a35-a03);
  a03=(a01*a35);
  a03=(a03*a04);
  a20=(a20-a03);
  a47=(a47*a15);
  a07=(a09/a07);
  a45=(a45/a27);
  a45=(a45*a42);
  a45=(a45*a10);
  a07=(a07-a45);
  a47=(a47*a07);
  a17=(a17*a21);
  a17=(a17*a15);
  a17=(a17*a49);
  a47=(a47-a17);
  a17=(a01*a47);
  a17=(a17*a04);
  a20=(a20-a17);
  a17=arg[2]? arg[2][18] : 0;
  a49=arg[2]? arg[2][17] : 0;
  a31=(a31-a32);
  a32=(a31*a05);
  a25=(a25-a26);
  a14=(a14+a24);
  a22=(a22*a14);
  a25=(a25-a22);
  a25=(a25+a28);
  a28=(a25*a04);
  a32=(a32+a28);
  a25=(a25*a05);
  a31=(a31*a04);
  a25=(a25-a31);
  a31=(a32/a25);
  a31=atan(a31);
  a31=casadi_sq(a31);
  a49=(a49*a31);
  a17=(a17+a49);
  a49=(a13*a17);
  a31=casadi_sq(a32);
  a28=casadi_sq(a25);
  a28=(a31+a28);
  a49=(a49*a28);
  a22=casadi_sq(a25);
  a31=(a31/a22);
  a30=(a30+a31);
  a30=sqrt(a30);
  a31=(a05/a30);
  a22=(1./a30);
  a14=(a22/a25);
  a14=(a14*a32);
  a14=(a14*a04);
  a31=(a31+a14);
  a49=(a49*a31);
  a49=(a49*a05);
  a20=(a20-a49);
  a13=(a13*a17);
  a13=(a13*a28);
  a30=(a04/a30);
  a22=(a22/a25);
  a22=(a22*a32);
  a22=(a22*a05);
  a30=(a30-a22);
  a13=(a13*a30);
  a13=(a13*a04);
  a20=(a20-a13);
  a13=arg[2]? arg[2][29] : 0;
  a30=(a13*a01);
  a30=(a30*a34);
  a30=(a30*a33);
  a30=(a30*a44);
  a30=(a30*a05);
  a20=(a20+a30);
  a01=(a13*a01);
  a01=(a01*a34);
  a01=(a01*a38);
  a01=(a01*a44);
  a01=(a01*a04);
  a20=(a20+a01);
  a18=(a20/a18);
  a40=(a40*a47);
  a36=(a36*a02);
  a40=(a40+a36);
  a46=(a06*a46);
  a46=(a46*a10);
  a40=(a40+a46);
  a06=(a06*a35);
  a06=(a06*a09);
  a40=(a40-a06);
  a06=(a13*a34);
  a35=arg[2]? arg[2][30] : 0;
  a09=(a35*a09);
  a39=(a39-a09);
  a06=(a06*a39);
  a06=(a06*a33);
  a06=(a06*a44);
  a40=(a40+a06);
  a13=(a13*a34);
  a35=(a35*a10);
  a35=(a35+a19);
  a13=(a13*a35);
  a13=(a13*a38);
  a13=(a13*a44);
  a40=(a40+a13);
  a20=(a16*a20);
  a40=(a40-a20);
  a40=(a40/a12);
  a16=(a16*a40);
  a18=(a18-a16);
  a08=(a08*a18);
  a19=(a19*a40);
  a08=(a08+a19);
  a19=(-a08);
  if (res[1]!=0) res[1][0]=a19;
  if (res[1]!=0) res[1][1]=a40;
  a00=(a00-a08);
  if (res[2]!=0) res[2][0]=a00;
  a11=(a11+a40);
  if (res[2]!=0) res[2][1]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_lie(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_lie_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_lie_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_lie_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_lie_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_lie_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_lie_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_lie_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_lie_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_lie_name_out(casadi_int i) {
  switch (i) {
    case 0: return "H";
    case 1: return "G";
    case 2: return "phi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_lie_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_lie_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_lie_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_lie_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_T:(x[4],p[40])->(z[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[1]? arg[1][37] : 0;
  a1=arg[1]? arg[1][0] : 0;
  a2=arg[0]? arg[0][0] : 0;
  a3=cos(a2);
  a3=(a1*a3);
  a0=(a0+a3);
  a3=arg[1]? arg[1][15] : 0;
  a4=arg[0]? arg[0][1] : 0;
  a5=cos(a4);
  a5=(a3*a5);
  a0=(a0+a5);
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a4;
  a0=arg[1]? arg[1][38] : 0;
  a5=arg[0]? arg[0][2] : 0;
  a1=(a1*a5);
  a2=sin(a2);
  a1=(a1*a2);
  a0=(a0-a1);
  a1=arg[0]? arg[0][3] : 0;
  a3=(a3*a1);
  a4=sin(a4);
  a3=(a3*a4);
  a0=(a0-a3);
  if (res[0]!=0) res[0][2]=a0;
  if (res[0]!=0) res[0][3]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_T(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_T_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_T_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_T_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_T_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_T_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_T_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_T_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_T_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_T_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_T_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_T_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_T_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_T_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_energy:(x[4],p[40])->(kinetic,potential) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=5.0000000000000000e-01;
  a01=arg[0]? arg[0][3] : 0;
  a02=(a00*a01);
  a03=arg[1]? arg[1][5] : 0;
  a04=arg[1]? arg[1][14] : 0;
  a03=(a03+a04);
  a03=(a01*a03);
  a04=arg[1]? arg[1][11] : 0;
  a05=arg[1]? arg[1][4] : 0;
  a06=arg[1]? arg[1][7] : 0;
  a07=(a05*a06);
  a04=(a04+a07);
  a07=arg[1]? arg[1][33] : 0;
  a08=arg[1]? arg[1][35] : 0;
  a09=(a07-a08);
  a10=arg[1]? arg[1][0] : 0;
  a11=arg[0]? arg[0][2] : 0;
  a12=(a10*a11);
  a13=arg[0]? arg[0][0] : 0;
  a14=cos(a13);
  a12=(a12*a14);
  a09=(a09+a12);
  a15=arg[1]? arg[1][15] : 0;
  a16=(a15*a01);
  a17=arg[0]? arg[0][1] : 0;
  a18=cos(a17);
  a16=(a16*a18);
  a09=(a09+a16);
  a16=(a09*a18);
  a19=arg[1]? arg[1][38] : 0;
  a11=(a10*a11);
  a13=sin(a13);
  a11=(a11*a13);
  a13=(a19-a11);
  a20=(a15*a01);
  a17=sin(a17);
  a20=(a20*a17);
  a13=(a13-a20);
  a20=(a13*a17);
  a16=(a16-a20);
  a20=(a04*a16);
  a03=(a03+a20);
  a20=arg[1]? arg[1][13] : 0;
  a21=arg[1]? arg[1][6] : 0;
  a22=(a05*a21);
  a20=(a20-a22);
  a13=(a13*a18);
  a09=(a09*a17);
  a13=(a13+a09);
  a09=(a20*a13);
  a03=(a03+a09);
  a02=(a02*a03);
  a04=(a01*a04);
  a03=arg[1]? arg[1][10] : 0;
  a03=(a03+a05);
  a03=(a03*a16);
  a04=(a04+a03);
  a04=(a00*a04);
  a04=(a04*a16);
  a02=(a02+a04);
  a01=(a01*a20);
  a20=arg[1]? arg[1][12] : 0;
  a20=(a20+a05);
  a20=(a20*a13);
  a01=(a01+a20);
  a01=(a00*a01);
  a01=(a01*a13);
  a02=(a02+a01);
  a00=(a00*a10);
  a01=arg[1]? arg[1][2] : 0;
  a13=arg[1]? arg[1][1] : 0;
  a01=(a01+a13);
  a00=(a00*a01);
  a19=(a19-a11);
  a19=casadi_sq(a19);
  a07=(a07-a08);
  a07=(a07+a12);
  a07=casadi_sq(a07);
  a19=(a19+a07);
  a00=(a00*a19);
  a02=(a02+a00);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[1]? arg[1][31] : 0;
  a00=(a02*a05);
  a21=(a21*a17);
  a19=(a10*a14);
  a21=(a21-a19);
  a15=(a15*a18);
  a21=(a21-a15);
  a06=(a06*a18);
  a21=(a21-a06);
  a00=(a00*a21);
  a21=arg[1]? arg[1][9] : 0;
  a06=arg[1]? arg[1][8] : 0;
  a06=(a06*a17);
  a06=(a06-a19);
  a06=(a06-a15);
  a06=(a21*a06);
  a15=arg[1]? arg[1][37] : 0;
  a13=(a02*a13);
  a19=arg[1]? arg[1][3] : 0;
  a13=(a13-a19);
  a19=(a10*a13);
  a19=(a19-a21);
  a02=(a02*a05);
  a19=(a19+a02);
  a15=(a15*a19);
  a06=(a06+a15);
  a00=(a00-a06);
  a10=casadi_sq(a10);
  a10=(a10*a13);
  a10=(a10*a14);
  a00=(a00-a10);
  if (res[1]!=0) res[1][0]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_energy_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_energy_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_energy_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_energy_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_energy_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_energy_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_energy_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_energy_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_energy_name_out(casadi_int i) {
  switch (i) {
    case 0: return "kinetic";
    case 1: return "potential";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_energy_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_energy_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_energy_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_energy_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_flow:(x[4],p[40])->(vx[3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=arg[1]? arg[1][33] : 0;
  a01=arg[1]? arg[1][35] : 0;
  a02=(a00-a01);
  a03=arg[1]? arg[1][36] : 0;
  a04=arg[1]? arg[1][37] : 0;
  a05=arg[1]? arg[1][0] : 0;
  a06=arg[0]? arg[0][0] : 0;
  a07=cos(a06);
  a08=(a05*a07);
  a09=(a04+a08);
  a09=(a03*a09);
  a02=(a02-a09);
  a09=arg[0]? arg[0][2] : 0;
  a10=(a05*a09);
  a10=(a10*a07);
  a02=(a02+a10);
  a02=(a02*a07);
  a07=arg[1]? arg[1][38] : 0;
  a05=(a05*a09);
  a06=sin(a06);
  a05=(a05*a06);
  a09=(a07-a05);
  a09=(a09*a06);
  a02=(a02-a09);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00-a01);
  a09=(a04+a08);
  a06=arg[1]? arg[1][15] : 0;
  a11=arg[0]? arg[0][1] : 0;
  a12=cos(a11);
  a13=(a06*a12);
  a09=(a09+a13);
  a09=(a03*a09);
  a02=(a02-a09);
  a02=(a02+a10);
  a09=arg[0]? arg[0][3] : 0;
  a14=(a06*a09);
  a14=(a14*a12);
  a02=(a02+a14);
  a02=(a02*a12);
  a14=(a07-a05);
  a15=(a06*a09);
  a11=sin(a11);
  a15=(a15*a11);
  a14=(a14-a15);
  a14=(a14*a11);
  a02=(a02-a14);
  if (res[0]!=0) res[0][1]=a02;
  a00=(a00-a01);
  a01=arg[1]? arg[1][16] : 0;
  a02=(a01*a11);
  a14=(a02+a13);
  a14=(a09*a14);
  a00=(a00+a14);
  a04=(a04+a08);
  a04=(a04+a02);
  a04=(a04+a13);
  a03=(a03*a04);
  a00=(a00-a03);
  a00=(a00+a10);
  a00=(a00*a12);
  a01=(a01*a12);
  a06=(a06*a11);
  a01=(a01-a06);
  a09=(a09*a01);
  a07=(a07+a09);
  a07=(a07-a05);
  a07=(a07*a11);
  a00=(a00-a07);
  if (res[0]!=0) res[0][2]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_flow(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_flow_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_flow_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_flow_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_flow_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_flow_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_flow_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_flow_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_flow_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_flow_name_out(casadi_int i) {
  switch (i) {
    case 0: return "vx";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_flow_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_flow_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_flow_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_flow_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_tension:(x[4],u[2],p[40])->(T,F_tow[2],F_vehicle[2]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79;
  a00=arg[0]? arg[0][3] : 0;
  a01=arg[2]? arg[2][11] : 0;
  a02=arg[2]? arg[2][4] : 0;
  a03=arg[2]? arg[2][7] : 0;
  a04=(a02*a03);
  a05=(a01+a04);
  a06=(a00*a05);
  a07=arg[2]? arg[2][10] : 0;
  a07=(a07+a02);
  a08=arg[2]? arg[2][33] : 0;
  a09=arg[2]? arg[2][35] : 0;
  a10=(a08-a09);
  a11=arg[2]? arg[2][0] : 0;
  a12=arg[0]? arg[0][2] : 0;
  a13=(a11*a12);
  a14=arg[0]? arg[0][0] : 0;
  a15=cos(a14);
  a13=(a13*a15);
  a10=(a10+a13);
  a16=arg[2]? arg[2][15] : 0;
  a17=(a16*a00);
  a18=arg[0]? arg[0][1] : 0;
  a19=cos(a18);
  a17=(a17*a19);
  a10=(a10+a17);
  a20=(a10*a19);
  a21=arg[2]? arg[2][38] : 0;
  a22=(a11*a12);
  a14=sin(a14);
  a22=(a22*a14);
  a23=(a21-a22);
  a24=(a16*a00);
  a18=sin(a18);
  a24=(a24*a18);
  a23=(a23-a24);
  a24=(a23*a18);
  a25=(a20-a24);
  a25=(a07*a25);
  a06=(a06+a25);
  a25=(a12*a15);
  a25=(a25*a19);
  a26=(a12*a14);
  a26=(a26*a18);
  a25=(a25+a26);
  a25=(a06*a25);
  a26=arg[2]? arg[2][13] : 0;
  a27=arg[2]? arg[2][6] : 0;
  a28=(a02*a27);
  a26=(a26-a28);
  a28=(a00*a26);
  a29=arg[2]? arg[2][12] : 0;
  a29=(a29+a02);
  a30=(a23*a19);
  a31=(a10*a18);
  a31=(a30+a31);
  a31=(a29*a31);
  a28=(a28+a31);
  a31=(a12*a15);
  a31=(a31*a18);
  a32=(a12*a19);
  a32=(a32*a14);
  a31=(a31-a32);
  a31=(a28*a31);
  a25=(a25+a31);
  a31=arg[2]? arg[2][23] : 0;
  a32=arg[2]? arg[2][22] : 0;
  a33=arg[2]? arg[2][25] : 0;
  a34=arg[1]? arg[1][0] : 0;
  a33=(a33+a34);
  a34=(a08-a09);
  a35=arg[2]? arg[2][36] : 0;
  a36=arg[2]? arg[2][37] : 0;
  a37=(a11*a15);
  a38=(a36+a37);
  a39=(a16*a19);
  a38=(a38+a39);
  a38=(a35*a38);
  a34=(a34-a38);
  a34=(a34+a13);
  a34=(a34+a17);
  a17=(a34*a18);
  a30=(a30+a17);
  a34=(a34*a19);
  a34=(a34-a24);
  a17=(a30/a34);
  a17=atan(a17);
  a33=(a33+a17);
  a38=casadi_sq(a33);
  a32=(a32*a38);
  a31=(a31+a32);
  a32=casadi_sq(a30);
  a38=casadi_sq(a34);
  a38=(a32+a38);
  a40=(a31*a38);
  a41=1.;
  a42=casadi_sq(a34);
  a32=(a32/a42);
  a32=(a41+a32);
  a32=sqrt(a32);
  a42=(a18/a32);
  a43=(1./a32);
  a44=(a43/a34);
  a44=(a44*a30);
  a44=(a44*a19);
  a42=(a42-a44);
  a40=(a40*a42);
  a44=arg[2]? arg[2][24] : 0;
  a45=(a44*a38);
  a46=(a19/a32);
  a47=(a43/a34);
  a47=(a47*a30);
  a47=(a47*a18);
  a46=(a46+a47);
  a45=(a45*a46);
  a45=(a45*a33);
  a40=(a40-a45);
  a45=(a40*a15);
  a25=(a25+a45);
  a45=(a44*a38);
  a43=(a43/a34);
  a43=(a43*a30);
  a43=(a43*a19);
  a32=(a18/a32);
  a43=(a43-a32);
  a45=(a45*a43);
  a45=(a45*a33);
  a32=(a31*a38);
  a32=(a32*a46);
  a45=(a45-a32);
  a32=(a45*a14);
  a25=(a25+a32);
  a32=arg[2]? arg[2][27] : 0;
  a30=arg[2]? arg[2][26] : 0;
  a34=arg[1]? arg[1][1] : 0;
  a47=arg[2]? arg[2][16] : 0;
  a48=(a47*a19);
  a49=(a16*a18);
  a48=(a48-a49);
  a50=(a00*a48);
  a50=(a21+a50);
  a50=(a50-a22);
  a51=(a50*a19);
  a52=(a08-a09);
  a47=(a47*a18);
  a53=(a47+a39);
  a54=(a00*a53);
  a52=(a52+a54);
  a54=(a36+a37);
  a54=(a54+a47);
  a54=(a54+a39);
  a54=(a35*a54);
  a52=(a52-a54);
  a52=(a52+a13);
  a54=(a52*a18);
  a51=(a51+a54);
  a52=(a52*a19);
  a50=(a50*a18);
  a52=(a52-a50);
  a50=(a51/a52);
  a50=atan(a50);
  a34=(a34+a50);
  a50=casadi_sq(a34);
  a30=(a30*a50);
  a32=(a32+a30);
  a30=casadi_sq(a51);
  a50=casadi_sq(a52);
  a50=(a30+a50);
  a54=(a32*a50);
  a47=casadi_sq(a52);
  a30=(a30/a47);
  a30=(a41+a30);
  a30=sqrt(a30);
  a47=(a18/a30);
  a55=(1./a30);
  a56=(a55/a52);
  a56=(a56*a51);
  a56=(a56*a19);
  a47=(a47-a56);
  a54=(a54*a47);
  a56=arg[2]? arg[2][28] : 0;
  a57=(a56*a34);
  a57=(a57*a50);
  a58=(a19/a30);
  a59=(a55/a52);
  a59=(a59*a51);
  a59=(a59*a18);
  a58=(a58+a59);
  a57=(a57*a58);
  a54=(a54-a57);
  a57=(a54*a15);
  a25=(a25+a57);
  a57=(a56*a34);
  a57=(a57*a50);
  a55=(a55/a52);
  a55=(a55*a51);
  a55=(a55*a19);
  a30=(a18/a30);
  a55=(a55-a30);
  a57=(a57*a55);
  a30=(a32*a50);
  a30=(a30*a58);
  a57=(a57-a30);
  a30=(a57*a14);
  a25=(a25+a30);
  a30=arg[2]? arg[2][9] : 0;
  a51=(a30*a15);
  a25=(a25-a51);
  a51=(a15*a19);
  a52=(a14*a18);
  a51=(a51+a52);
  a52=(a12*a51);
  a59=(a15*a19);
  a60=(a14*a18);
  a59=(a59+a60);
  a59=(a00*a59);
  a52=(a52-a59);
  a52=(a52*a06);
  a25=(a25-a52);
  a52=(a15*a18);
  a59=(a19*a14);
  a52=(a52-a59);
  a52=(a12*a52);
  a59=(a19*a14);
  a60=(a15*a18);
  a59=(a59-a60);
  a60=(a00*a59);
  a52=(a52+a60);
  a52=(a52*a28);
  a25=(a25-a52);
  a52=(a16*a18);
  a60=arg[2]? arg[2][8] : 0;
  a60=(a60*a19);
  a60=(a52+a60);
  a60=(a30*a60);
  a61=arg[2]? arg[2][31] : 0;
  a62=(a61*a02);
  a27=(a27*a19);
  a52=(a52+a27);
  a03=(a03*a18);
  a52=(a52+a03);
  a62=(a62*a52);
  a60=(a60-a62);
  a62=arg[2]? arg[2][34] : 0;
  a52=(a62*a19);
  a03=(a11*a12);
  a03=(a03*a15);
  a03=(a03*a18);
  a27=(a11*a12);
  a27=(a27*a19);
  a27=(a27*a14);
  a03=(a03-a27);
  a27=(a12*a03);
  a63=(a52+a27);
  a23=(a23*a19);
  a10=(a10*a18);
  a23=(a23+a10);
  a10=(a00*a23);
  a63=(a63-a10);
  a64=arg[2]? arg[2][39] : 0;
  a65=(a64*a18);
  a63=(a63-a65);
  a66=(a05*a63);
  a67=(a62*a18);
  a68=(a11*a12);
  a68=(a68*a15);
  a68=(a68*a19);
  a69=(a11*a12);
  a69=(a69*a14);
  a69=(a69*a18);
  a68=(a68+a69);
  a69=(a12*a68);
  a70=(a67-a69);
  a20=(a20-a24);
  a24=(a16*a00);
  a71=casadi_sq(a19);
  a24=(a24*a71);
  a20=(a20-a24);
  a24=(a16*a00);
  a71=casadi_sq(a18);
  a24=(a24*a71);
  a20=(a20-a24);
  a24=(a00*a20);
  a70=(a70+a24);
  a71=(a64*a19);
  a70=(a70+a71);
  a72=(a26*a70);
  a66=(a66+a72);
  a23=(a06*a23);
  a66=(a66+a23);
  a20=(a28*a20);
  a66=(a66-a20);
  a20=(a07*a16);
  a20=(a20*a63);
  a66=(a66+a20);
  a60=(a60-a66);
  a66=(a11*a15);
  a66=(a66*a18);
  a20=(a11*a19);
  a20=(a20*a14);
  a66=(a66-a20);
  a20=(a26*a66);
  a23=(a11*a15);
  a23=(a23*a19);
  a72=(a11*a14);
  a72=(a72*a18);
  a23=(a23+a72);
  a01=(a01+a04);
  a04=(a07*a16);
  a01=(a01+a04);
  a04=(a23*a01);
  a20=(a20+a04);
  a04=casadi_sq(a23);
  a04=(a04*a07);
  a72=casadi_sq(a66);
  a72=(a72*a29);
  a04=(a04+a72);
  a72=arg[2]? arg[2][2] : 0;
  a73=arg[2]? arg[2][1] : 0;
  a72=(a72+a73);
  a74=(a11*a72);
  a75=casadi_sq(a11);
  a74=(a74*a75);
  a04=(a04+a74);
  a20=(a20/a04);
  a74=(a30*a11);
  a74=(a74*a14);
  a73=(a61*a73);
  a76=arg[2]? arg[2][3] : 0;
  a73=(a73-a76);
  a76=(a75*a73);
  a76=(a76*a14);
  a74=(a74-a76);
  a76=(a11*a61);
  a76=(a76*a02);
  a76=(a76*a14);
  a74=(a74-a76);
  a76=(a12*a66);
  a77=(a11*a19);
  a77=(a77*a14);
  a78=(a11*a15);
  a78=(a78*a18);
  a77=(a77-a78);
  a77=(a00*a77);
  a76=(a76+a77);
  a76=(a76*a06);
  a77=(a00*a23);
  a78=(a11*a15);
  a78=(a78*a19);
  a79=(a11*a14);
  a79=(a79*a18);
  a78=(a78+a79);
  a78=(a12*a78);
  a77=(a77-a78);
  a77=(a77*a28);
  a76=(a76+a77);
  a03=(a06*a03);
  a76=(a76-a03);
  a68=(a28*a68);
  a76=(a76+a68);
  a68=(a11*a72);
  a12=casadi_sq(a12);
  a03=(a11*a12);
  a03=(a03*a14);
  a77=(a62-a03);
  a77=(a11*a77);
  a77=(a77*a15);
  a12=(a11*a12);
  a12=(a12*a15);
  a78=(a64-a12);
  a78=(a11*a78);
  a78=(a78*a14);
  a77=(a77-a78);
  a68=(a68*a77);
  a76=(a76+a68);
  a68=(a07*a23);
  a68=(a68*a63);
  a76=(a76+a68);
  a68=(a29*a66);
  a68=(a68*a70);
  a76=(a76+a68);
  a74=(a74-a76);
  a76=(a20*a74);
  a60=(a60-a76);
  a76=arg[2]? arg[2][5] : 0;
  a68=arg[2]? arg[2][14] : 0;
  a76=(a76+a68);
  a68=(a05*a16);
  a76=(a76+a68);
  a01=(a16*a01);
  a76=(a76+a01);
  a01=casadi_sq(a20);
  a01=(a01*a04);
  a76=(a76-a01);
  a60=(a60/a76);
  a48=(a48*a54);
  a53=(a53*a57);
  a48=(a48+a53);
  a53=(a16*a45);
  a53=(a53*a19);
  a48=(a48+a53);
  a53=(a16*a40);
  a53=(a53*a18);
  a48=(a48-a53);
  a53=arg[2]? arg[2][29] : 0;
  a01=(a53*a38);
  a68=arg[2]? arg[2][30] : 0;
  a70=(a68*a18);
  a39=(a39-a70);
  a01=(a01*a39);
  a01=(a01*a43);
  a01=(a01*a17);
  a48=(a48+a01);
  a01=(a53*a38);
  a68=(a68*a19);
  a68=(a68+a49);
  a01=(a01*a68);
  a01=(a01*a46);
  a01=(a01*a17);
  a48=(a48+a01);
  a45=(a11*a45);
  a45=(a45*a15);
  a57=(a11*a57);
  a57=(a57*a15);
  a45=(a45+a57);
  a40=(a11*a40);
  a40=(a40*a14);
  a45=(a45-a40);
  a54=(a11*a54);
  a54=(a54*a14);
  a45=(a45-a54);
  a54=arg[2]? arg[2][18] : 0;
  a40=arg[2]? arg[2][17] : 0;
  a21=(a21-a22);
  a22=(a21*a15);
  a08=(a08-a09);
  a36=(a36+a37);
  a35=(a35*a36);
  a08=(a08-a35);
  a08=(a08+a13);
  a13=(a08*a14);
  a22=(a22+a13);
  a08=(a08*a15);
  a21=(a21*a14);
  a08=(a08-a21);
  a21=(a22/a08);
  a21=atan(a21);
  a21=casadi_sq(a21);
  a40=(a40*a21);
  a54=(a54+a40);
  a40=(a75*a54);
  a21=casadi_sq(a22);
  a13=casadi_sq(a08);
  a13=(a21+a13);
  a40=(a40*a13);
  a35=casadi_sq(a08);
  a21=(a21/a35);
  a41=(a41+a21);
  a41=sqrt(a41);
  a21=(a15/a41);
  a35=(1./a41);
  a36=(a35/a08);
  a36=(a36*a22);
  a36=(a36*a14);
  a21=(a21+a36);
  a40=(a40*a21);
  a40=(a40*a15);
  a45=(a45-a40);
  a75=(a75*a54);
  a75=(a75*a13);
  a41=(a14/a41);
  a35=(a35/a08);
  a35=(a35*a22);
  a35=(a35*a15);
  a41=(a41-a35);
  a75=(a75*a41);
  a75=(a75*a14);
  a45=(a45-a75);
  a75=(a53*a11);
  a75=(a75*a38);
  a75=(a75*a43);
  a75=(a75*a17);
  a75=(a75*a15);
  a45=(a45+a75);
  a75=(a53*a11);
  a75=(a75*a38);
  a75=(a75*a46);
  a75=(a75*a17);
  a75=(a75*a14);
  a45=(a45+a75);
  a75=(a20*a45);
  a48=(a48-a75);
  a48=(a48/a76);
  a76=(a60+a48);
  a05=(a76*a05);
  a52=(a52+a27);
  a52=(a52-a10);
  a74=(a74/a04);
  a60=(a20*a60);
  a74=(a74-a60);
  a45=(a45/a04);
  a20=(a20*a48);
  a45=(a45-a20);
  a74=(a74+a45);
  a23=(a74*a23);
  a52=(a52+a23);
  a16=(a76*a16);
  a52=(a52+a16);
  a52=(a52-a65);
  a07=(a07*a52);
  a05=(a05+a07);
  a59=(a05*a59);
  a25=(a25-a59);
  a76=(a76*a26);
  a67=(a67-a69);
  a67=(a67+a24);
  a66=(a74*a66);
  a67=(a67+a66);
  a67=(a67+a71);
  a29=(a29*a67);
  a76=(a76+a29);
  a51=(a76*a51);
  a25=(a25-a51);
  a73=(a11*a73);
  a73=(a73*a15);
  a25=(a25+a73);
  a73=(a61*a02);
  a73=(a73*a15);
  a25=(a25+a73);
  a72=(a11*a72);
  a73=(a11*a74);
  a73=(a73*a15);
  a62=(a62+a73);
  a62=(a62-a03);
  a62=(a62*a14);
  a74=(a11*a74);
  a74=(a74*a14);
  a64=(a64-a74);
  a64=(a64-a12);
  a64=(a64*a15);
  a62=(a62+a64);
  a72=(a72*a62);
  a25=(a25-a72);
  a72=(a53*a38);
  a72=(a72*a46);
  a72=(a72*a17);
  a72=(a72*a15);
  a25=(a25-a72);
  a72=(a53*a38);
  a72=(a72*a43);
  a72=(a72*a17);
  a72=(a72*a14);
  a25=(a25+a72);
  a72=(a11*a54);
  a72=(a72*a13);
  a72=(a72*a41);
  a72=(a72*a15);
  a25=(a25+a72);
  a11=(a11*a54);
  a11=(a11*a13);
  a11=(a11*a21);
  a11=(a11*a14);
  a25=(a25-a11);
  if (res[0]!=0) res[0][0]=a25;
  a14=(a25*a14);
  if (res[1]!=0) res[1][0]=a14;
  a25=(a25*a15);
  if (res[1]!=0) res[1][1]=a25;
  a25=(a05*a19);
  a15=(a76*a18);
  a25=(a25+a15);
  a15=(a00*a28);
  a15=(a15*a19);
  a25=(a25+a15);
  a15=(a00*a06);
  a15=(a15*a18);
  a25=(a25-a15);
  a15=(a31*a38);
  a15=(a15*a46);
  a25=(a25+a15);
  a15=(a32*a50);
  a15=(a15*a58);
  a25=(a25+a15);
  a15=(a44*a38);
  a15=(a15*a43);
  a15=(a15*a33);
  a25=(a25-a15);
  a15=(a56*a34);
  a15=(a15*a50);
  a15=(a15*a55);
  a25=(a25-a15);
  a15=(a53*a38);
  a15=(a15*a43);
  a15=(a15*a17);
  a25=(a25-a15);
  if (res[2]!=0) res[2][0]=a25;
  a76=(a76*a19);
  a30=(a30+a76);
  a61=(a61*a02);
  a30=(a30-a61);
  a05=(a05*a18);
  a30=(a30-a05);
  a06=(a00*a06);
  a06=(a06*a19);
  a30=(a30-a06);
  a00=(a00*a28);
  a00=(a00*a18);
  a30=(a30-a00);
  a31=(a31*a38);
  a31=(a31*a42);
  a30=(a30-a31);
  a32=(a32*a50);
  a32=(a32*a47);
  a30=(a30-a32);
  a44=(a44*a38);
  a44=(a44*a46);
  a44=(a44*a33);
  a30=(a30+a44);
  a56=(a56*a34);
  a56=(a56*a50);
  a56=(a56*a58);
  a30=(a30+a56);
  a53=(a53*a38);
  a53=(a53*a46);
  a53=(a53*a17);
  a30=(a30+a53);
  if (res[2]!=0) res[2][1]=a30;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_tension(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_tension_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_tension_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_tension_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_tension_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_tension_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_tension_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_tension_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_tension_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_tension_name_out(casadi_int i) {
  switch (i) {
    case 0: return "T";
    case 1: return "F_tow";
    case 2: return "F_vehicle";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_tension_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_tension_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_tension_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_tension_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_Tinv:(z[4],p[40])->(x[4]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=-1.;
  a1=1.;
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][37] : 0;
  a2=(a2-a3);
  a3=arg[1]? arg[1][15] : 0;
  a4=arg[0]? arg[0][1] : 0;
  a5=cos(a4);
  a5=(a3*a5);
  a2=(a2-a5);
  a5=arg[1]? arg[1][0] : 0;
  a2=(a2/a5);
  a2=casadi_fmin(a1,a2);
  a0=casadi_fmax(a0,a2);
  a2=acos(a0);
  a2=(-a2);
  if (res[0]!=0) res[0][0]=a2;
  if (res[0]!=0) res[0][1]=a4;
  a5=(1./a5);
  a0=casadi_sq(a0);
  a1=(a1-a0);
  a1=sqrt(a1);
  a5=(a5/a1);
  a1=arg[1]? arg[1][38] : 0;
  a0=arg[0]? arg[0][2] : 0;
  a1=(a1-a0);
  a0=arg[0]? arg[0][3] : 0;
  a3=(a3*a0);
  a4=sin(a4);
  a3=(a3*a4);
  a1=(a1-a3);
  a5=(a5*a1);
  a5=(-a5);
  if (res[0]!=0) res[0][2]=a5;
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_Tinv(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_Tinv_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_Tinv_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_Tinv_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_Tinv_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_Tinv_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_Tinv_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_Tinv_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_Tinv_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_Tinv_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_Tinv_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_Tinv_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_Tinv_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_Tinv_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


