/* GENERATED FILE: do NOT edit by hand.
 * Model functions of the tuvgen towed-underwater-vehicle model, n = 2 cable segments.
 * Generator: derive/emit.py (tuvgen generator 1); inputs: derive/lagrange.py, derive/to_casadi.py, derive/emit.py, tuvgen/data/parameters.toml; options aoa=atan, cable=dissertation,lumped.
 * SymPy 1.14.0, CasADi 3.8.2.
 * Regenerate with: make derive N=2
 * State x = (x_1..x_n, x_{n+1}, xd_1..xd_{n+1}) [rad, rad/s]; u = (u1, u2) [rad];
 * p in the order of tuvgen/data/parameters.toml (listed in manifest.json beside this file).
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) tuv_n2_ ## ID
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
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void tuv_n2_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int tuv_n2_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int tuv_n2_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {35, 1, 1};
static const casadi_int casadi_s3[3] = {3, 3, 1};
static const casadi_int casadi_s4[3] = {3, 1, 1};
static const casadi_int casadi_s5[3] = {4, 1, 1};
static const casadi_int casadi_s6[3] = {1, 1, 1};

/* tuv_n2_ode:(x[6],u[2],p[35])->(xdot[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=5.0000000000000000e-01;
  a04=arg[2]? arg[2][9] : 0;
  a05=(a03*a04);
  a06=arg[2]? arg[2][0] : 0;
  a05=(a05*a06);
  a07=arg[0]? arg[0][0] : 0;
  a08=sin(a07);
  a05=(a05*a08);
  a09=-5.0000000000000000e-01;
  a10=casadi_sq(a06);
  a11=(a09*a10);
  a12=arg[2]? arg[2][31] : 0;
  a13=arg[2]? arg[2][1] : 0;
  a14=(a12*a13);
  a15=arg[2]? arg[2][3] : 0;
  a14=(a14-a15);
  a11=(a11*a14);
  a11=(a11*a08);
  a05=(a05+a11);
  a11=(a09*a06);
  a11=(a11*a12);
  a15=arg[2]? arg[2][4] : 0;
  a11=(a11*a15);
  a11=(a11*a08);
  a05=(a05+a11);
  a11=(a03*a06);
  a07=cos(a07);
  a11=(a11*a07);
  a16=arg[0]? arg[0][2] : 0;
  a17=sin(a16);
  a11=(a11*a17);
  a18=(a09*a06);
  a16=cos(a16);
  a18=(a18*a16);
  a18=(a18*a08);
  a11=(a11+a18);
  a18=(a00*a11);
  a19=(a03*a06);
  a19=(a19*a16);
  a19=(a19*a08);
  a20=(a09*a06);
  a20=(a20*a07);
  a20=(a20*a17);
  a19=(a19+a20);
  a19=(a02*a19);
  a18=(a18+a19);
  a19=arg[2]? arg[2][11] : 0;
  a20=arg[2]? arg[2][7] : 0;
  a21=(a15*a20);
  a22=(a19+a21);
  a23=(a02*a22);
  a24=arg[2]? arg[2][10] : 0;
  a24=(a24+a15);
  a25=arg[2]? arg[2][33] : 0;
  a26=arg[2]? arg[2][15] : 0;
  a27=(a26*a02);
  a27=(a27*a16);
  a27=(a25+a27);
  a28=(a03*a06);
  a28=(a28*a00);
  a28=(a28*a07);
  a27=(a27+a28);
  a29=(a03*a06);
  a29=(a29*a01);
  a30=arg[0]? arg[0][1] : 0;
  a31=cos(a30);
  a29=(a29*a31);
  a27=(a27+a29);
  a32=(a27*a16);
  a33=(a09*a06);
  a33=(a33*a00);
  a33=(a33*a08);
  a34=(a26*a02);
  a34=(a34*a17);
  a34=(a33-a34);
  a35=(a09*a06);
  a35=(a35*a01);
  a30=sin(a30);
  a35=(a35*a30);
  a34=(a34+a35);
  a36=(a34*a17);
  a37=(a32-a36);
  a38=(a24*a37);
  a23=(a23+a38);
  a18=(a18*a23);
  a38=(a09*a06);
  a38=(a38*a07);
  a38=(a38*a16);
  a39=(a09*a06);
  a39=(a39*a08);
  a39=(a39*a17);
  a38=(a38+a39);
  a38=(a00*a38);
  a39=(a03*a06);
  a39=(a39*a07);
  a39=(a39*a16);
  a40=(a03*a06);
  a40=(a40*a08);
  a40=(a40*a17);
  a39=(a39+a40);
  a40=(a02*a39);
  a38=(a38+a40);
  a40=arg[2]? arg[2][13] : 0;
  a41=arg[2]? arg[2][6] : 0;
  a42=(a15*a41);
  a40=(a40-a42);
  a42=(a02*a40);
  a43=arg[2]? arg[2][12] : 0;
  a43=(a43+a15);
  a44=(a34*a16);
  a45=(a27*a17);
  a44=(a44+a45);
  a45=(a43*a44);
  a42=(a42+a45);
  a38=(a38*a42);
  a18=(a18+a38);
  a38=(a03*a06);
  a38=(a38*a00);
  a38=(a38*a07);
  a38=(a38*a17);
  a45=(a09*a06);
  a45=(a45*a00);
  a45=(a45*a16);
  a45=(a45*a08);
  a38=(a38+a45);
  a45=(a23*a38);
  a18=(a18-a45);
  a45=(a09*a06);
  a45=(a45*a00);
  a45=(a45*a07);
  a45=(a45*a16);
  a46=(a09*a06);
  a46=(a46*a00);
  a46=(a46*a08);
  a46=(a46*a17);
  a45=(a45+a46);
  a46=(a42*a45);
  a18=(a18-a46);
  a46=(a24*a39);
  a47=arg[2]? arg[2][34] : 0;
  a48=(a47*a16);
  a38=(a00*a38);
  a48=(a48+a38);
  a38=(a03*a06);
  a38=(a38*a01);
  a38=(a38*a31);
  a38=(a38*a17);
  a49=(a09*a06);
  a49=(a49*a01);
  a49=(a49*a16);
  a49=(a49*a30);
  a38=(a38+a49);
  a49=(a01*a38);
  a48=(a48+a49);
  a34=(a34*a16);
  a27=(a27*a17);
  a34=(a34+a27);
  a27=(a02*a34);
  a48=(a48-a27);
  a46=(a46*a48);
  a18=(a18+a46);
  a46=(a43*a11);
  a27=(a47*a17);
  a45=(a00*a45);
  a27=(a27+a45);
  a45=(a09*a06);
  a45=(a45*a01);
  a45=(a45*a31);
  a45=(a45*a16);
  a49=(a09*a06);
  a49=(a49*a01);
  a49=(a49*a30);
  a49=(a49*a17);
  a45=(a45+a49);
  a49=(a01*a45);
  a27=(a27+a49);
  a32=(a32-a36);
  a36=(a26*a02);
  a49=casadi_sq(a16);
  a36=(a36*a49);
  a32=(a32-a36);
  a36=(a26*a02);
  a49=casadi_sq(a17);
  a36=(a36*a49);
  a32=(a32-a36);
  a36=(a02*a32);
  a27=(a27+a36);
  a46=(a46*a27);
  a18=(a18+a46);
  a46=(a03*a06);
  a36=arg[2]? arg[2][2] : 0;
  a36=(a36+a13);
  a46=(a46*a36);
  a13=(a03*a06);
  a49=(a09*a06);
  a50=casadi_sq(a00);
  a49=(a49*a50);
  a49=(a49*a08);
  a51=(a47+a49);
  a13=(a13*a51);
  a13=(a13*a07);
  a51=2.5000000000000000e-01;
  a52=(a51*a10);
  a52=(a52*a50);
  a52=(a52*a07);
  a52=(a52*a08);
  a13=(a13+a52);
  a46=(a46*a13);
  a18=(a18+a46);
  a46=(a03*a06);
  a46=(a46*a36);
  a13=(a03*a06);
  a47=(a47+a49);
  a49=(a09*a06);
  a52=casadi_sq(a01);
  a49=(a49*a52);
  a49=(a49*a30);
  a47=(a47+a49);
  a13=(a13*a47);
  a13=(a13*a07);
  a49=(a09*a06);
  a53=(a09*a06);
  a53=(a53*a50);
  a53=(a53*a07);
  a50=(a09*a06);
  a50=(a50*a52);
  a50=(a50*a31);
  a53=(a53+a50);
  a49=(a49*a53);
  a49=(a49*a08);
  a13=(a13+a49);
  a46=(a46*a13);
  a18=(a18+a46);
  a05=(a05-a18);
  a18=casadi_sq(a39);
  a18=(a18*a24);
  a46=casadi_sq(a11);
  a46=(a46*a43);
  a18=(a18+a46);
  a46=(a06*a36);
  a13=(a51*a10);
  a46=(a46*a13);
  a18=(a18+a46);
  a46=(a05/a18);
  a13=(a24*a39);
  a49=(a03*a06);
  a49=(a49*a31);
  a49=(a49*a16);
  a50=(a03*a06);
  a50=(a50*a30);
  a50=(a50*a17);
  a49=(a49+a50);
  a13=(a13*a49);
  a50=(a43*a11);
  a52=(a03*a06);
  a52=(a52*a31);
  a52=(a52*a17);
  a54=(a09*a06);
  a54=(a54*a16);
  a54=(a54*a30);
  a52=(a52+a54);
  a50=(a50*a52);
  a13=(a13+a50);
  a50=(a03*a06);
  a50=(a50*a36);
  a54=(a51*a10);
  a54=(a54*a07);
  a54=(a54*a31);
  a55=(a51*a10);
  a55=(a55*a08);
  a55=(a55*a30);
  a54=(a54+a55);
  a50=(a50*a54);
  a13=(a13+a50);
  a13=(a13/a18);
  a50=(a03*a04);
  a50=(a50*a06);
  a50=(a50*a30);
  a54=-2.5000000000000000e-01;
  a55=(a54*a10);
  a55=(a55*a14);
  a55=(a55*a30);
  a50=(a50+a55);
  a55=(a09*a06);
  a55=(a55*a12);
  a55=(a55*a15);
  a55=(a55*a30);
  a50=(a50+a55);
  a55=(a01*a52);
  a14=(a03*a06);
  a14=(a14*a16);
  a14=(a14*a30);
  a56=(a09*a06);
  a56=(a56*a31);
  a56=(a56*a17);
  a14=(a14+a56);
  a14=(a02*a14);
  a55=(a55+a14);
  a55=(a55*a23);
  a14=(a09*a06);
  a14=(a14*a31);
  a14=(a14*a16);
  a56=(a09*a06);
  a56=(a56*a30);
  a56=(a56*a17);
  a14=(a14+a56);
  a01=(a01*a14);
  a14=(a02*a49);
  a01=(a01+a14);
  a01=(a01*a42);
  a55=(a55+a01);
  a38=(a23*a38);
  a55=(a55-a38);
  a45=(a42*a45);
  a55=(a55-a45);
  a45=(a24*a49);
  a45=(a45*a48);
  a55=(a55+a45);
  a45=(a43*a52);
  a45=(a45*a27);
  a55=(a55+a45);
  a45=(a03*a06);
  a45=(a45*a36);
  a38=(a03*a06);
  a38=(a38*a47);
  a38=(a38*a31);
  a47=(a09*a06);
  a47=(a47*a53);
  a47=(a47*a30);
  a38=(a38+a47);
  a45=(a45*a38);
  a55=(a55+a45);
  a50=(a50-a55);
  a55=(a13*a05);
  a50=(a50-a55);
  a55=casadi_sq(a49);
  a55=(a55*a24);
  a45=casadi_sq(a52);
  a45=(a45*a43);
  a55=(a55+a45);
  a45=(a03*a06);
  a45=(a45*a36);
  a36=(a51*a10);
  a45=(a45*a36);
  a55=(a55+a45);
  a45=casadi_sq(a13);
  a45=(a45*a18);
  a55=(a55-a45);
  a45=(a50/a55);
  a52=(a40*a52);
  a19=(a19+a21);
  a21=(a24*a26);
  a19=(a19+a21);
  a49=(a49*a19);
  a52=(a52+a49);
  a11=(a40*a11);
  a39=(a39*a19);
  a11=(a11+a39);
  a11=(a11/a18);
  a39=(a11*a13);
  a39=(a39*a18);
  a52=(a52-a39);
  a52=(a52/a55);
  a39=(a26*a17);
  a49=arg[2]? arg[2][8] : 0;
  a49=(a49*a16);
  a49=(a39+a49);
  a04=(a04*a49);
  a12=(a12*a15);
  a41=(a41*a16);
  a39=(a39+a41);
  a20=(a20*a17);
  a39=(a39+a20);
  a12=(a12*a39);
  a04=(a04-a12);
  a12=(a22*a48);
  a40=(a40*a27);
  a12=(a12+a40);
  a23=(a23*a34);
  a12=(a12+a23);
  a42=(a42*a32);
  a12=(a12-a42);
  a24=(a24*a26);
  a24=(a24*a48);
  a12=(a12+a24);
  a04=(a04-a12);
  a05=(a11*a05);
  a04=(a04-a05);
  a50=(a52*a50);
  a04=(a04-a50);
  a50=arg[2]? arg[2][5] : 0;
  a05=arg[2]? arg[2][14] : 0;
  a50=(a50+a05);
  a22=(a22*a26);
  a50=(a50+a22);
  a19=(a26*a19);
  a50=(a50+a19);
  a19=casadi_sq(a11);
  a19=(a19*a18);
  a50=(a50-a19);
  a19=casadi_sq(a52);
  a19=(a19*a55);
  a50=(a50-a19);
  a04=(a04/a50);
  a19=(a52*a04);
  a45=(a45-a19);
  a19=(a13*a45);
  a46=(a46-a19);
  a19=(a11*a04);
  a46=(a46-a19);
  a19=(a03*a06);
  a22=arg[2]? arg[2][24] : 0;
  a05=casadi_sq(a44);
  a12=casadi_sq(a37);
  a12=(a05+a12);
  a24=(a22*a12);
  a48=1.;
  a42=casadi_sq(a37);
  a05=(a05/a42);
  a05=(a48+a05);
  a05=sqrt(a05);
  a42=(1./a05);
  a32=(a42/a37);
  a32=(a32*a44);
  a32=(a32*a16);
  a23=(a17/a05);
  a32=(a32-a23);
  a24=(a24*a32);
  a23=arg[2]? arg[2][25] : 0;
  a34=arg[1]? arg[1][0] : 0;
  a23=(a23+a34);
  a34=(a44/a37);
  a34=atan(a34);
  a23=(a23+a34);
  a24=(a24*a23);
  a40=arg[2]? arg[2][23] : 0;
  a27=arg[2]? arg[2][22] : 0;
  a39=casadi_sq(a23);
  a27=(a27*a39);
  a40=(a40+a27);
  a27=(a40*a12);
  a39=(a16/a05);
  a20=(a42/a37);
  a20=(a20*a44);
  a20=(a20*a17);
  a39=(a39+a20);
  a27=(a27*a39);
  a24=(a24-a27);
  a19=(a19*a24);
  a19=(a19*a07);
  a27=(a03*a06);
  a20=arg[2]? arg[2][28] : 0;
  a41=arg[1]? arg[1][1] : 0;
  a15=arg[2]? arg[2][16] : 0;
  a49=(a15*a16);
  a21=(a26*a17);
  a49=(a49-a21);
  a36=(a02*a49);
  a36=(a36+a33);
  a36=(a36+a35);
  a43=(a36*a16);
  a15=(a15*a17);
  a38=(a26*a16);
  a15=(a15+a38);
  a02=(a02*a15);
  a02=(a25+a02);
  a02=(a02+a28);
  a02=(a02+a29);
  a47=(a02*a17);
  a43=(a43+a47);
  a02=(a02*a16);
  a36=(a36*a17);
  a02=(a02-a36);
  a36=(a43/a02);
  a36=atan(a36);
  a41=(a41+a36);
  a36=(a20*a41);
  a47=casadi_sq(a43);
  a53=casadi_sq(a02);
  a53=(a47+a53);
  a36=(a36*a53);
  a01=casadi_sq(a02);
  a47=(a47/a01);
  a47=(a48+a47);
  a47=sqrt(a47);
  a01=(1./a47);
  a14=(a01/a02);
  a14=(a14*a43);
  a14=(a14*a16);
  a56=(a17/a47);
  a14=(a14-a56);
  a36=(a36*a14);
  a14=arg[2]? arg[2][27] : 0;
  a56=arg[2]? arg[2][26] : 0;
  a57=casadi_sq(a41);
  a56=(a56*a57);
  a14=(a14+a56);
  a56=(a14*a53);
  a57=(a16/a47);
  a58=(a01/a02);
  a58=(a58*a43);
  a58=(a58*a17);
  a57=(a57+a58);
  a56=(a56*a57);
  a36=(a36-a56);
  a27=(a27*a36);
  a27=(a27*a07);
  a19=(a19+a27);
  a27=(a09*a06);
  a40=(a40*a12);
  a05=(a17/a05);
  a42=(a42/a37);
  a42=(a42*a44);
  a42=(a42*a16);
  a05=(a05-a42);
  a40=(a40*a05);
  a22=(a22*a12);
  a22=(a22*a39);
  a22=(a22*a23);
  a40=(a40-a22);
  a27=(a27*a40);
  a27=(a27*a08);
  a19=(a19+a27);
  a27=(a09*a06);
  a14=(a14*a53);
  a47=(a17/a47);
  a01=(a01/a02);
  a01=(a01*a43);
  a01=(a01*a16);
  a47=(a47-a01);
  a14=(a14*a47);
  a20=(a20*a41);
  a20=(a20*a53);
  a20=(a20*a57);
  a14=(a14-a20);
  a27=(a27*a14);
  a27=(a27*a08);
  a19=(a19+a27);
  a27=(a54*a10);
  a20=arg[2]? arg[2][18] : 0;
  a57=arg[2]? arg[2][17] : 0;
  a53=(a25+a28);
  a41=(a53*a08);
  a47=(a09*a06);
  a47=(a47*a00);
  a47=(a47*a07);
  a47=(a47*a08);
  a41=(a41+a47);
  a53=(a53*a07);
  a47=(a03*a06);
  a47=(a47*a00);
  a00=casadi_sq(a08);
  a47=(a47*a00);
  a53=(a53+a47);
  a47=(a41/a53);
  a47=atan(a47);
  a47=casadi_sq(a47);
  a47=(a57*a47);
  a47=(a20+a47);
  a27=(a27*a47);
  a00=casadi_sq(a53);
  a01=casadi_sq(a41);
  a00=(a00+a01);
  a27=(a27*a00);
  a43=casadi_sq(a53);
  a01=(a01/a43);
  a01=(a48+a01);
  a01=sqrt(a01);
  a43=(a08/a01);
  a02=(1./a01);
  a22=(a02/a53);
  a22=(a22*a41);
  a22=(a22*a07);
  a43=(a43-a22);
  a27=(a27*a43);
  a27=(a27*a08);
  a19=(a19+a27);
  a27=(a54*a10);
  a33=(a33+a35);
  a35=(a33*a31);
  a25=(a25+a28);
  a25=(a25+a29);
  a29=(a25*a30);
  a35=(a35+a29);
  a25=(a25*a31);
  a33=(a33*a30);
  a25=(a25-a33);
  a33=(a35/a25);
  a33=atan(a33);
  a33=casadi_sq(a33);
  a57=(a57*a33);
  a20=(a20+a57);
  a27=(a27*a20);
  a57=casadi_sq(a35);
  a33=casadi_sq(a25);
  a33=(a57+a33);
  a27=(a27*a33);
  a29=casadi_sq(a25);
  a57=(a57/a29);
  a48=(a48+a57);
  a48=sqrt(a48);
  a57=(a30/a48);
  a29=(1./a48);
  a28=(a29/a25);
  a28=(a28*a35);
  a28=(a28*a31);
  a57=(a57-a28);
  a27=(a27*a57);
  a27=(a27*a08);
  a19=(a19+a27);
  a27=(a51*a10);
  a27=(a27*a47);
  a27=(a27*a00);
  a01=(a07/a01);
  a02=(a02/a53);
  a02=(a02*a41);
  a02=(a02*a08);
  a01=(a01+a02);
  a27=(a27*a01);
  a27=(a27*a07);
  a19=(a19-a27);
  a27=(a51*a10);
  a27=(a27*a20);
  a27=(a27*a33);
  a48=(a31/a48);
  a29=(a29/a25);
  a29=(a29*a35);
  a29=(a29*a30);
  a48=(a48+a29);
  a27=(a27*a48);
  a27=(a27*a07);
  a19=(a19-a27);
  a27=arg[2]? arg[2][29] : 0;
  a29=(a03*a27);
  a29=(a29*a06);
  a29=(a29*a12);
  a29=(a29*a32);
  a29=(a29*a34);
  a29=(a29*a07);
  a19=(a19+a29);
  a29=(a09*a27);
  a29=(a29*a06);
  a29=(a29*a12);
  a29=(a29*a39);
  a29=(a29*a34);
  a29=(a29*a08);
  a19=(a19-a29);
  a18=(a19/a18);
  a29=(a03*a06);
  a29=(a29*a24);
  a29=(a29*a31);
  a08=(a03*a06);
  a08=(a08*a36);
  a08=(a08*a31);
  a29=(a29+a08);
  a08=(a09*a06);
  a08=(a08*a40);
  a08=(a08*a30);
  a29=(a29+a08);
  a08=(a09*a06);
  a08=(a08*a14);
  a08=(a08*a30);
  a29=(a29+a08);
  a54=(a54*a10);
  a54=(a54*a20);
  a54=(a54*a33);
  a54=(a54*a57);
  a54=(a54*a30);
  a29=(a29+a54);
  a51=(a51*a10);
  a51=(a51*a20);
  a51=(a51*a33);
  a51=(a51*a48);
  a51=(a51*a31);
  a29=(a29-a51);
  a03=(a03*a27);
  a03=(a03*a06);
  a03=(a03*a12);
  a03=(a03*a32);
  a03=(a03*a34);
  a03=(a03*a31);
  a29=(a29+a03);
  a09=(a09*a27);
  a09=(a09*a06);
  a09=(a09*a12);
  a09=(a09*a39);
  a09=(a09*a34);
  a09=(a09*a30);
  a29=(a29-a09);
  a09=(a13*a19);
  a29=(a29-a09);
  a55=(a29/a55);
  a49=(a49*a14);
  a15=(a15*a36);
  a49=(a49+a15);
  a24=(a26*a24);
  a24=(a24*a16);
  a49=(a49+a24);
  a26=(a26*a40);
  a26=(a26*a17);
  a49=(a49-a26);
  a26=(a27*a12);
  a40=arg[2]? arg[2][30] : 0;
  a17=(a40*a17);
  a38=(a38-a17);
  a26=(a26*a38);
  a26=(a26*a32);
  a26=(a26*a34);
  a49=(a49+a26);
  a27=(a27*a12);
  a40=(a40*a16);
  a40=(a40+a21);
  a27=(a27*a40);
  a27=(a27*a39);
  a27=(a27*a34);
  a49=(a49+a27);
  a19=(a11*a19);
  a49=(a49-a19);
  a29=(a52*a29);
  a49=(a49-a29);
  a49=(a49/a50);
  a52=(a52*a49);
  a55=(a55-a52);
  a13=(a13*a55);
  a18=(a18-a13);
  a11=(a11*a49);
  a18=(a18-a11);
  a46=(a46+a18);
  if (res[0]!=0) res[0][3]=a46;
  a45=(a45+a55);
  if (res[0]!=0) res[0][4]=a45;
  a04=(a04+a49);
  if (res[0]!=0) res[0][5]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_ode(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_ode_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_ode_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_ode_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_ode_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_ode_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_ode_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_ode_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_ode_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_ode_name_out(casadi_int i) {
  switch (i) {
    case 0: return "xdot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_ode_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_ode_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_ode_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_ode_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_eom:(x[6],u[2],p[35])->(E[3x3],F[3],tau_bg[3],tau_h[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49;
  a00=5.0000000000000000e-01;
  a01=arg[2]? arg[2][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a03);
  a02=(a02*a04);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a05);
  a02=(a02*a06);
  a07=(a00*a01);
  a03=sin(a03);
  a07=(a07*a03);
  a05=sin(a05);
  a07=(a07*a05);
  a02=(a02+a07);
  a07=casadi_sq(a02);
  a08=arg[2]? arg[2][10] : 0;
  a09=arg[2]? arg[2][4] : 0;
  a08=(a08+a09);
  a07=(a07*a08);
  a10=(a00*a01);
  a10=(a10*a04);
  a10=(a10*a05);
  a11=-5.0000000000000000e-01;
  a12=(a11*a01);
  a12=(a12*a06);
  a12=(a12*a03);
  a10=(a10+a12);
  a12=casadi_sq(a10);
  a13=arg[2]? arg[2][12] : 0;
  a13=(a13+a09);
  a12=(a12*a13);
  a07=(a07+a12);
  a12=arg[2]? arg[2][2] : 0;
  a14=arg[2]? arg[2][1] : 0;
  a12=(a12+a14);
  a15=(a01*a12);
  a16=2.5000000000000000e-01;
  a17=casadi_sq(a01);
  a18=(a16*a17);
  a15=(a15*a18);
  a07=(a07+a15);
  if (res[0]!=0) res[0][0]=a07;
  a07=(a08*a02);
  a15=(a00*a01);
  a18=arg[0]? arg[0][1] : 0;
  a19=cos(a18);
  a15=(a15*a19);
  a15=(a15*a06);
  a20=(a00*a01);
  a18=sin(a18);
  a20=(a20*a18);
  a20=(a20*a05);
  a15=(a15+a20);
  a07=(a07*a15);
  a20=(a13*a10);
  a21=(a00*a01);
  a21=(a21*a19);
  a21=(a21*a05);
  a22=(a11*a01);
  a22=(a22*a06);
  a22=(a22*a18);
  a21=(a21+a22);
  a20=(a20*a21);
  a07=(a07+a20);
  a20=(a00*a01);
  a20=(a20*a12);
  a22=(a16*a17);
  a22=(a22*a04);
  a22=(a22*a19);
  a23=(a16*a17);
  a23=(a23*a03);
  a23=(a23*a18);
  a22=(a22+a23);
  a20=(a20*a22);
  a07=(a07+a20);
  if (res[0]!=0) res[0][1]=a07;
  a20=arg[2]? arg[2][13] : 0;
  a22=arg[2]? arg[2][6] : 0;
  a23=(a09*a22);
  a20=(a20-a23);
  a23=(a20*a10);
  a24=arg[2]? arg[2][11] : 0;
  a25=arg[2]? arg[2][7] : 0;
  a26=(a09*a25);
  a27=(a24+a26);
  a28=arg[2]? arg[2][15] : 0;
  a29=(a08*a28);
  a27=(a27+a29);
  a29=(a02*a27);
  a29=(a23+a29);
  if (res[0]!=0) res[0][2]=a29;
  if (res[0]!=0) res[0][3]=a07;
  a07=casadi_sq(a15);
  a07=(a07*a08);
  a29=casadi_sq(a21);
  a29=(a29*a13);
  a07=(a07+a29);
  a29=(a00*a01);
  a29=(a29*a12);
  a30=(a16*a17);
  a29=(a29*a30);
  a07=(a07+a29);
  if (res[0]!=0) res[0][4]=a07;
  a07=(a20*a21);
  a29=(a15*a27);
  a29=(a07+a29);
  if (res[0]!=0) res[0][5]=a29;
  a24=(a24+a26);
  a26=(a24*a02);
  a26=(a26+a23);
  a23=(a08*a28);
  a23=(a23*a02);
  a26=(a26+a23);
  if (res[0]!=0) res[0][6]=a26;
  a26=(a24*a15);
  a26=(a26+a07);
  a07=(a08*a28);
  a07=(a07*a15);
  a26=(a26+a07);
  if (res[0]!=0) res[0][7]=a26;
  a26=arg[2]? arg[2][5] : 0;
  a07=arg[2]? arg[2][14] : 0;
  a26=(a26+a07);
  a07=(a24*a28);
  a26=(a26+a07);
  a27=(a28*a27);
  a26=(a26+a27);
  if (res[0]!=0) res[0][8]=a26;
  a26=arg[0]? arg[0][3] : 0;
  a27=(a26*a10);
  a07=arg[0]? arg[0][5] : 0;
  a23=(a00*a01);
  a23=(a23*a06);
  a23=(a23*a03);
  a29=(a11*a01);
  a29=(a29*a04);
  a29=(a29*a05);
  a23=(a23+a29);
  a23=(a07*a23);
  a27=(a27+a23);
  a23=(a07*a24);
  a29=arg[2]? arg[2][33] : 0;
  a30=(a28*a07);
  a30=(a30*a06);
  a30=(a29+a30);
  a31=(a00*a01);
  a31=(a31*a26);
  a31=(a31*a04);
  a30=(a30+a31);
  a32=(a00*a01);
  a33=arg[0]? arg[0][4] : 0;
  a32=(a32*a33);
  a32=(a32*a19);
  a30=(a30+a32);
  a34=(a30*a06);
  a35=(a11*a01);
  a35=(a35*a26);
  a35=(a35*a03);
  a36=(a28*a07);
  a36=(a36*a05);
  a36=(a35-a36);
  a37=(a11*a01);
  a37=(a37*a33);
  a37=(a37*a18);
  a36=(a36+a37);
  a38=(a36*a05);
  a39=(a34-a38);
  a40=(a08*a39);
  a23=(a23+a40);
  a27=(a27*a23);
  a40=(a11*a01);
  a40=(a40*a04);
  a40=(a40*a06);
  a41=(a11*a01);
  a41=(a41*a03);
  a41=(a41*a05);
  a40=(a40+a41);
  a40=(a26*a40);
  a41=(a07*a02);
  a40=(a40+a41);
  a41=(a07*a20);
  a42=(a36*a06);
  a43=(a30*a05);
  a42=(a42+a43);
  a43=(a13*a42);
  a41=(a41+a43);
  a40=(a40*a41);
  a27=(a27+a40);
  a40=(a00*a01);
  a40=(a40*a26);
  a40=(a40*a04);
  a40=(a40*a05);
  a43=(a11*a01);
  a43=(a43*a26);
  a43=(a43*a06);
  a43=(a43*a03);
  a40=(a40+a43);
  a43=(a23*a40);
  a27=(a27-a43);
  a43=(a11*a01);
  a43=(a43*a26);
  a43=(a43*a04);
  a43=(a43*a06);
  a44=(a11*a01);
  a44=(a44*a26);
  a44=(a44*a03);
  a44=(a44*a05);
  a43=(a43+a44);
  a44=(a41*a43);
  a27=(a27-a44);
  a02=(a08*a02);
  a44=arg[2]? arg[2][34] : 0;
  a45=(a44*a06);
  a40=(a26*a40);
  a45=(a45+a40);
  a40=(a00*a01);
  a40=(a40*a33);
  a40=(a40*a19);
  a40=(a40*a05);
  a46=(a11*a01);
  a46=(a46*a33);
  a46=(a46*a06);
  a46=(a46*a18);
  a40=(a40+a46);
  a46=(a33*a40);
  a45=(a45+a46);
  a36=(a36*a06);
  a30=(a30*a05);
  a36=(a36+a30);
  a30=(a07*a36);
  a45=(a45-a30);
  a02=(a02*a45);
  a27=(a27+a02);
  a10=(a13*a10);
  a02=(a44*a05);
  a43=(a26*a43);
  a02=(a02+a43);
  a43=(a11*a01);
  a43=(a43*a33);
  a43=(a43*a19);
  a43=(a43*a06);
  a30=(a11*a01);
  a30=(a30*a33);
  a30=(a30*a18);
  a30=(a30*a05);
  a43=(a43+a30);
  a30=(a33*a43);
  a02=(a02+a30);
  a34=(a34-a38);
  a38=(a28*a07);
  a30=casadi_sq(a06);
  a38=(a38*a30);
  a34=(a34-a38);
  a38=(a28*a07);
  a30=casadi_sq(a05);
  a38=(a38*a30);
  a34=(a34-a38);
  a38=(a07*a34);
  a02=(a02+a38);
  a10=(a10*a02);
  a27=(a27+a10);
  a10=(a00*a01);
  a10=(a10*a12);
  a38=(a00*a01);
  a30=(a11*a01);
  a46=casadi_sq(a26);
  a30=(a30*a46);
  a30=(a30*a03);
  a47=(a44+a30);
  a38=(a38*a47);
  a38=(a38*a04);
  a47=(a16*a17);
  a47=(a47*a46);
  a47=(a47*a04);
  a47=(a47*a03);
  a38=(a38+a47);
  a10=(a10*a38);
  a27=(a27+a10);
  a10=(a00*a01);
  a10=(a10*a12);
  a38=(a00*a01);
  a44=(a44+a30);
  a30=(a11*a01);
  a47=casadi_sq(a33);
  a30=(a30*a47);
  a30=(a30*a18);
  a44=(a44+a30);
  a38=(a38*a44);
  a38=(a38*a04);
  a30=(a11*a01);
  a48=(a11*a01);
  a48=(a48*a46);
  a48=(a48*a04);
  a46=(a11*a01);
  a46=(a46*a47);
  a46=(a46*a19);
  a48=(a48+a46);
  a30=(a30*a48);
  a30=(a30*a03);
  a38=(a38+a30);
  a10=(a10*a38);
  a27=(a27+a10);
  if (res[1]!=0) res[1][0]=a27;
  a27=(a33*a21);
  a10=(a00*a01);
  a10=(a10*a06);
  a10=(a10*a18);
  a38=(a11*a01);
  a38=(a38*a19);
  a38=(a38*a05);
  a10=(a10+a38);
  a10=(a07*a10);
  a27=(a27+a10);
  a27=(a27*a23);
  a10=(a11*a01);
  a10=(a10*a19);
  a10=(a10*a06);
  a38=(a11*a01);
  a38=(a38*a18);
  a38=(a38*a05);
  a10=(a10+a38);
  a33=(a33*a10);
  a10=(a07*a15);
  a33=(a33+a10);
  a33=(a33*a41);
  a27=(a27+a33);
  a40=(a23*a40);
  a27=(a27-a40);
  a43=(a41*a43);
  a27=(a27-a43);
  a15=(a08*a15);
  a15=(a15*a45);
  a27=(a27+a15);
  a13=(a13*a21);
  a13=(a13*a02);
  a27=(a27+a13);
  a13=(a00*a01);
  a13=(a13*a12);
  a12=(a00*a01);
  a12=(a12*a44);
  a12=(a12*a19);
  a44=(a11*a01);
  a44=(a44*a48);
  a44=(a44*a18);
  a12=(a12+a44);
  a13=(a13*a12);
  a27=(a27+a13);
  if (res[1]!=0) res[1][1]=a27;
  a24=(a24*a45);
  a20=(a20*a02);
  a24=(a24+a20);
  a23=(a23*a36);
  a24=(a24+a23);
  a41=(a41*a34);
  a24=(a24-a41);
  a08=(a08*a28);
  a08=(a08*a45);
  a24=(a24+a08);
  if (res[1]!=0) res[1][2]=a24;
  a24=arg[2]? arg[2][9] : 0;
  a08=(a00*a24);
  a08=(a08*a01);
  a08=(a08*a03);
  a45=(a11*a17);
  a41=arg[2]? arg[2][31] : 0;
  a14=(a41*a14);
  a34=arg[2]? arg[2][3] : 0;
  a14=(a14-a34);
  a45=(a45*a14);
  a45=(a45*a03);
  a08=(a08+a45);
  a45=(a11*a01);
  a45=(a45*a41);
  a45=(a45*a09);
  a45=(a45*a03);
  a08=(a08+a45);
  if (res[2]!=0) res[2][0]=a08;
  a08=(a00*a24);
  a08=(a08*a01);
  a08=(a08*a18);
  a45=-2.5000000000000000e-01;
  a34=(a45*a17);
  a34=(a34*a14);
  a34=(a34*a18);
  a08=(a08+a34);
  a34=(a11*a01);
  a34=(a34*a41);
  a34=(a34*a09);
  a34=(a34*a18);
  a08=(a08+a34);
  if (res[2]!=0) res[2][1]=a08;
  a08=(a28*a05);
  a34=arg[2]? arg[2][8] : 0;
  a34=(a34*a06);
  a34=(a08+a34);
  a24=(a24*a34);
  a41=(a41*a09);
  a22=(a22*a06);
  a08=(a08+a22);
  a25=(a25*a05);
  a08=(a08+a25);
  a41=(a41*a08);
  a24=(a24-a41);
  if (res[2]!=0) res[2][2]=a24;
  a24=(a00*a01);
  a41=arg[2]? arg[2][24] : 0;
  a08=casadi_sq(a42);
  a25=casadi_sq(a39);
  a25=(a08+a25);
  a22=(a41*a25);
  a09=1.;
  a34=casadi_sq(a39);
  a08=(a08/a34);
  a08=(a09+a08);
  a08=sqrt(a08);
  a34=(1./a08);
  a14=(a34/a39);
  a14=(a14*a42);
  a14=(a14*a06);
  a23=(a05/a08);
  a14=(a14-a23);
  a22=(a22*a14);
  a23=arg[2]? arg[2][25] : 0;
  a36=arg[1]? arg[1][0] : 0;
  a23=(a23+a36);
  a36=(a42/a39);
  a36=atan(a36);
  a23=(a23+a36);
  a22=(a22*a23);
  a20=arg[2]? arg[2][23] : 0;
  a02=arg[2]? arg[2][22] : 0;
  a27=casadi_sq(a23);
  a02=(a02*a27);
  a20=(a20+a02);
  a02=(a20*a25);
  a27=(a06/a08);
  a13=(a34/a39);
  a13=(a13*a42);
  a13=(a13*a05);
  a27=(a27+a13);
  a02=(a02*a27);
  a22=(a22-a02);
  a24=(a24*a22);
  a24=(a24*a04);
  a02=(a00*a01);
  a13=arg[2]? arg[2][28] : 0;
  a12=arg[1]? arg[1][1] : 0;
  a44=arg[2]? arg[2][16] : 0;
  a48=(a44*a06);
  a21=(a28*a05);
  a48=(a48-a21);
  a15=(a07*a48);
  a15=(a15+a35);
  a15=(a15+a37);
  a43=(a15*a06);
  a44=(a44*a05);
  a40=(a28*a06);
  a44=(a44+a40);
  a07=(a07*a44);
  a07=(a29+a07);
  a07=(a07+a31);
  a07=(a07+a32);
  a33=(a07*a05);
  a43=(a43+a33);
  a07=(a07*a06);
  a15=(a15*a05);
  a07=(a07-a15);
  a15=(a43/a07);
  a15=atan(a15);
  a12=(a12+a15);
  a15=(a13*a12);
  a33=casadi_sq(a43);
  a10=casadi_sq(a07);
  a10=(a33+a10);
  a15=(a15*a10);
  a38=casadi_sq(a07);
  a33=(a33/a38);
  a33=(a09+a33);
  a33=sqrt(a33);
  a38=(1./a33);
  a30=(a38/a07);
  a30=(a30*a43);
  a30=(a30*a06);
  a46=(a05/a33);
  a30=(a30-a46);
  a15=(a15*a30);
  a30=arg[2]? arg[2][27] : 0;
  a46=arg[2]? arg[2][26] : 0;
  a47=casadi_sq(a12);
  a46=(a46*a47);
  a30=(a30+a46);
  a46=(a30*a10);
  a47=(a06/a33);
  a49=(a38/a07);
  a49=(a49*a43);
  a49=(a49*a05);
  a47=(a47+a49);
  a46=(a46*a47);
  a15=(a15-a46);
  a02=(a02*a15);
  a02=(a02*a04);
  a24=(a24+a02);
  a02=(a11*a01);
  a20=(a20*a25);
  a08=(a05/a08);
  a34=(a34/a39);
  a34=(a34*a42);
  a34=(a34*a06);
  a08=(a08-a34);
  a20=(a20*a08);
  a41=(a41*a25);
  a41=(a41*a27);
  a41=(a41*a23);
  a20=(a20-a41);
  a02=(a02*a20);
  a02=(a02*a03);
  a24=(a24+a02);
  a02=(a11*a01);
  a30=(a30*a10);
  a33=(a05/a33);
  a38=(a38/a07);
  a38=(a38*a43);
  a38=(a38*a06);
  a33=(a33-a38);
  a30=(a30*a33);
  a13=(a13*a12);
  a13=(a13*a10);
  a13=(a13*a47);
  a30=(a30-a13);
  a02=(a02*a30);
  a02=(a02*a03);
  a24=(a24+a02);
  a02=(a45*a17);
  a13=arg[2]? arg[2][18] : 0;
  a47=arg[2]? arg[2][17] : 0;
  a10=(a29+a31);
  a12=(a10*a03);
  a33=(a11*a01);
  a33=(a33*a26);
  a33=(a33*a04);
  a33=(a33*a03);
  a12=(a12+a33);
  a10=(a10*a04);
  a33=(a00*a01);
  a33=(a33*a26);
  a26=casadi_sq(a03);
  a33=(a33*a26);
  a10=(a10+a33);
  a33=(a12/a10);
  a33=atan(a33);
  a33=casadi_sq(a33);
  a33=(a47*a33);
  a33=(a13+a33);
  a02=(a02*a33);
  a26=casadi_sq(a10);
  a38=casadi_sq(a12);
  a26=(a26+a38);
  a02=(a02*a26);
  a43=casadi_sq(a10);
  a38=(a38/a43);
  a38=(a09+a38);
  a38=sqrt(a38);
  a43=(a03/a38);
  a07=(1./a38);
  a41=(a07/a10);
  a41=(a41*a12);
  a41=(a41*a04);
  a43=(a43-a41);
  a02=(a02*a43);
  a02=(a02*a03);
  a24=(a24+a02);
  a02=(a45*a17);
  a35=(a35+a37);
  a37=(a35*a19);
  a29=(a29+a31);
  a29=(a29+a32);
  a32=(a29*a18);
  a37=(a37+a32);
  a29=(a29*a19);
  a35=(a35*a18);
  a29=(a29-a35);
  a35=(a37/a29);
  a35=atan(a35);
  a35=casadi_sq(a35);
  a47=(a47*a35);
  a13=(a13+a47);
  a02=(a02*a13);
  a47=casadi_sq(a37);
  a35=casadi_sq(a29);
  a35=(a47+a35);
  a02=(a02*a35);
  a32=casadi_sq(a29);
  a47=(a47/a32);
  a09=(a09+a47);
  a09=sqrt(a09);
  a47=(a18/a09);
  a32=(1./a09);
  a31=(a32/a29);
  a31=(a31*a37);
  a31=(a31*a19);
  a47=(a47-a31);
  a02=(a02*a47);
  a02=(a02*a03);
  a24=(a24+a02);
  a02=(a16*a17);
  a02=(a02*a33);
  a02=(a02*a26);
  a38=(a04/a38);
  a07=(a07/a10);
  a07=(a07*a12);
  a07=(a07*a03);
  a38=(a38+a07);
  a02=(a02*a38);
  a02=(a02*a04);
  a24=(a24-a02);
  a02=(a16*a17);
  a02=(a02*a13);
  a02=(a02*a35);
  a09=(a19/a09);
  a32=(a32/a29);
  a32=(a32*a37);
  a32=(a32*a18);
  a09=(a09+a32);
  a02=(a02*a09);
  a02=(a02*a04);
  a24=(a24-a02);
  a02=arg[2]? arg[2][29] : 0;
  a32=(a00*a02);
  a32=(a32*a01);
  a32=(a32*a25);
  a32=(a32*a14);
  a32=(a32*a36);
  a32=(a32*a04);
  a24=(a24+a32);
  a32=(a11*a02);
  a32=(a32*a01);
  a32=(a32*a25);
  a32=(a32*a27);
  a32=(a32*a36);
  a32=(a32*a03);
  a24=(a24-a32);
  if (res[3]!=0) res[3][0]=a24;
  a24=(a00*a01);
  a24=(a24*a22);
  a24=(a24*a19);
  a32=(a00*a01);
  a32=(a32*a15);
  a32=(a32*a19);
  a24=(a24+a32);
  a32=(a11*a01);
  a32=(a32*a20);
  a32=(a32*a18);
  a24=(a24+a32);
  a32=(a11*a01);
  a32=(a32*a30);
  a32=(a32*a18);
  a24=(a24+a32);
  a45=(a45*a17);
  a45=(a45*a13);
  a45=(a45*a35);
  a45=(a45*a47);
  a45=(a45*a18);
  a24=(a24+a45);
  a16=(a16*a17);
  a16=(a16*a13);
  a16=(a16*a35);
  a16=(a16*a09);
  a16=(a16*a19);
  a24=(a24-a16);
  a00=(a00*a02);
  a00=(a00*a01);
  a00=(a00*a25);
  a00=(a00*a14);
  a00=(a00*a36);
  a00=(a00*a19);
  a24=(a24+a00);
  a11=(a11*a02);
  a11=(a11*a01);
  a11=(a11*a25);
  a11=(a11*a27);
  a11=(a11*a36);
  a11=(a11*a18);
  a24=(a24-a11);
  if (res[3]!=0) res[3][1]=a24;
  a48=(a48*a30);
  a44=(a44*a15);
  a48=(a48+a44);
  a22=(a28*a22);
  a22=(a22*a06);
  a48=(a48+a22);
  a28=(a28*a20);
  a28=(a28*a05);
  a48=(a48-a28);
  a28=(a02*a25);
  a20=arg[2]? arg[2][30] : 0;
  a05=(a20*a05);
  a40=(a40-a05);
  a28=(a28*a40);
  a28=(a28*a14);
  a28=(a28*a36);
  a48=(a48+a28);
  a02=(a02*a25);
  a20=(a20*a06);
  a20=(a20+a21);
  a02=(a02*a20);
  a02=(a02*a27);
  a02=(a02*a36);
  a48=(a48+a02);
  if (res[3]!=0) res[3][2]=a48;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_eom(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_eom_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_eom_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_eom_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_eom_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_eom_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_eom_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_eom_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_eom_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_eom_name_out(casadi_int i) {
  switch (i) {
    case 0: return "E";
    case 1: return "F";
    case 2: return "tau_bg";
    case 3: return "tau_h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_eom_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_eom_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s4;
    case 3: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_eom_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_eom_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_output:(x[6],p[35])->(y[2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[1]? arg[1][15] : 0;
  a1=arg[0]? arg[0][2] : 0;
  a2=cos(a1);
  a0=(a0*a2);
  a2=5.0000000000000000e-01;
  a3=arg[1]? arg[1][0] : 0;
  a4=(a2*a3);
  a5=arg[0]? arg[0][0] : 0;
  a5=cos(a5);
  a4=(a4*a5);
  a0=(a0+a4);
  a2=(a2*a3);
  a3=arg[0]? arg[0][1] : 0;
  a3=cos(a3);
  a2=(a2*a3);
  a0=(a0+a2);
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_output(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_output_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_output_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_output_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_output_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_output_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_output_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_output_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_output_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_output_name_out(casadi_int i) {
  switch (i) {
    case 0: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_output_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_output_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_output_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_output_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_lie:(x[6],u[2],p[35])->(H[2],G[2],phi[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=-5.0000000000000000e-01;
  a01=arg[2]? arg[2][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][3] : 0;
  a02=(a02*a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a04);
  a02=(a02*a05);
  a02=(a02*a03);
  a06=(a00*a01);
  a07=arg[0]? arg[0][4] : 0;
  a06=(a06*a07);
  a08=arg[0]? arg[0][1] : 0;
  a09=cos(a08);
  a06=(a06*a09);
  a06=(a06*a07);
  a02=(a02+a06);
  a06=arg[2]? arg[2][15] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a11=(a06*a10);
  a12=arg[0]? arg[0][2] : 0;
  a13=cos(a12);
  a11=(a11*a13);
  a11=(a11*a10);
  a02=(a02-a11);
  a11=(a00*a01);
  a04=sin(a04);
  a11=(a11*a04);
  a14=5.0000000000000000e-01;
  a15=arg[2]? arg[2][9] : 0;
  a16=(a14*a15);
  a16=(a16*a01);
  a16=(a16*a04);
  a17=casadi_sq(a01);
  a18=(a00*a17);
  a19=arg[2]? arg[2][31] : 0;
  a20=arg[2]? arg[2][1] : 0;
  a21=(a19*a20);
  a22=arg[2]? arg[2][3] : 0;
  a21=(a21-a22);
  a18=(a18*a21);
  a18=(a18*a04);
  a16=(a16+a18);
  a18=(a00*a01);
  a18=(a18*a19);
  a22=arg[2]? arg[2][4] : 0;
  a18=(a18*a22);
  a18=(a18*a04);
  a16=(a16+a18);
  a18=(a14*a01);
  a18=(a18*a05);
  a12=sin(a12);
  a18=(a18*a12);
  a23=(a00*a01);
  a23=(a23*a13);
  a23=(a23*a04);
  a18=(a18+a23);
  a23=(a03*a18);
  a24=(a14*a01);
  a24=(a24*a13);
  a24=(a24*a04);
  a25=(a00*a01);
  a25=(a25*a05);
  a25=(a25*a12);
  a24=(a24+a25);
  a24=(a10*a24);
  a23=(a23+a24);
  a24=arg[2]? arg[2][11] : 0;
  a25=arg[2]? arg[2][7] : 0;
  a26=(a22*a25);
  a27=(a24+a26);
  a28=(a10*a27);
  a29=arg[2]? arg[2][10] : 0;
  a29=(a29+a22);
  a30=arg[2]? arg[2][33] : 0;
  a31=(a06*a10);
  a31=(a31*a13);
  a31=(a30+a31);
  a32=(a14*a01);
  a32=(a32*a03);
  a32=(a32*a05);
  a31=(a31+a32);
  a33=(a14*a01);
  a33=(a33*a07);
  a33=(a33*a09);
  a31=(a31+a33);
  a34=(a31*a13);
  a35=(a00*a01);
  a35=(a35*a03);
  a35=(a35*a04);
  a36=(a06*a10);
  a36=(a36*a12);
  a36=(a35-a36);
  a37=(a00*a01);
  a37=(a37*a07);
  a08=sin(a08);
  a37=(a37*a08);
  a36=(a36+a37);
  a38=(a36*a12);
  a39=(a34-a38);
  a40=(a29*a39);
  a28=(a28+a40);
  a23=(a23*a28);
  a40=(a00*a01);
  a40=(a40*a05);
  a40=(a40*a13);
  a41=(a00*a01);
  a41=(a41*a04);
  a41=(a41*a12);
  a40=(a40+a41);
  a40=(a03*a40);
  a41=(a14*a01);
  a41=(a41*a05);
  a41=(a41*a13);
  a42=(a14*a01);
  a42=(a42*a04);
  a42=(a42*a12);
  a41=(a41+a42);
  a42=(a10*a41);
  a40=(a40+a42);
  a42=arg[2]? arg[2][13] : 0;
  a43=arg[2]? arg[2][6] : 0;
  a44=(a22*a43);
  a42=(a42-a44);
  a44=(a10*a42);
  a45=arg[2]? arg[2][12] : 0;
  a45=(a45+a22);
  a46=(a36*a13);
  a47=(a31*a12);
  a46=(a46+a47);
  a47=(a45*a46);
  a44=(a44+a47);
  a40=(a40*a44);
  a23=(a23+a40);
  a40=(a14*a01);
  a40=(a40*a03);
  a40=(a40*a05);
  a40=(a40*a12);
  a47=(a00*a01);
  a47=(a47*a03);
  a47=(a47*a13);
  a47=(a47*a04);
  a40=(a40+a47);
  a47=(a28*a40);
  a23=(a23-a47);
  a47=(a00*a01);
  a47=(a47*a03);
  a47=(a47*a05);
  a47=(a47*a13);
  a48=(a00*a01);
  a48=(a48*a03);
  a48=(a48*a04);
  a48=(a48*a12);
  a47=(a47+a48);
  a48=(a44*a47);
  a23=(a23-a48);
  a48=(a29*a41);
  a49=arg[2]? arg[2][34] : 0;
  a50=(a49*a13);
  a40=(a03*a40);
  a50=(a50+a40);
  a40=(a14*a01);
  a40=(a40*a07);
  a40=(a40*a09);
  a40=(a40*a12);
  a51=(a00*a01);
  a51=(a51*a07);
  a51=(a51*a13);
  a51=(a51*a08);
  a40=(a40+a51);
  a51=(a07*a40);
  a50=(a50+a51);
  a36=(a36*a13);
  a31=(a31*a12);
  a36=(a36+a31);
  a31=(a10*a36);
  a50=(a50-a31);
  a48=(a48*a50);
  a23=(a23+a48);
  a48=(a45*a18);
  a31=(a49*a12);
  a47=(a03*a47);
  a31=(a31+a47);
  a47=(a00*a01);
  a47=(a47*a07);
  a47=(a47*a09);
  a47=(a47*a13);
  a51=(a00*a01);
  a51=(a51*a07);
  a51=(a51*a08);
  a51=(a51*a12);
  a47=(a47+a51);
  a51=(a07*a47);
  a31=(a31+a51);
  a34=(a34-a38);
  a38=(a06*a10);
  a51=casadi_sq(a13);
  a38=(a38*a51);
  a34=(a34-a38);
  a38=(a06*a10);
  a51=casadi_sq(a12);
  a38=(a38*a51);
  a34=(a34-a38);
  a38=(a10*a34);
  a31=(a31+a38);
  a48=(a48*a31);
  a23=(a23+a48);
  a48=(a14*a01);
  a38=arg[2]? arg[2][2] : 0;
  a38=(a38+a20);
  a48=(a48*a38);
  a20=(a14*a01);
  a51=(a00*a01);
  a52=casadi_sq(a03);
  a51=(a51*a52);
  a51=(a51*a04);
  a53=(a49+a51);
  a20=(a20*a53);
  a20=(a20*a05);
  a53=2.5000000000000000e-01;
  a54=(a53*a17);
  a54=(a54*a52);
  a54=(a54*a05);
  a54=(a54*a04);
  a20=(a20+a54);
  a48=(a48*a20);
  a23=(a23+a48);
  a48=(a14*a01);
  a48=(a48*a38);
  a20=(a14*a01);
  a49=(a49+a51);
  a51=(a00*a01);
  a54=casadi_sq(a07);
  a51=(a51*a54);
  a51=(a51*a08);
  a49=(a49+a51);
  a20=(a20*a49);
  a20=(a20*a05);
  a51=(a00*a01);
  a55=(a00*a01);
  a55=(a55*a52);
  a55=(a55*a05);
  a52=(a00*a01);
  a52=(a52*a54);
  a52=(a52*a09);
  a55=(a55+a52);
  a51=(a51*a55);
  a51=(a51*a04);
  a20=(a20+a51);
  a48=(a48*a20);
  a23=(a23+a48);
  a16=(a16-a23);
  a23=casadi_sq(a41);
  a23=(a23*a29);
  a48=casadi_sq(a18);
  a48=(a48*a45);
  a23=(a23+a48);
  a48=(a01*a38);
  a20=(a53*a17);
  a48=(a48*a20);
  a23=(a23+a48);
  a48=(a16/a23);
  a20=(a29*a41);
  a51=(a14*a01);
  a51=(a51*a09);
  a51=(a51*a13);
  a52=(a14*a01);
  a52=(a52*a08);
  a52=(a52*a12);
  a51=(a51+a52);
  a20=(a20*a51);
  a52=(a45*a18);
  a54=(a14*a01);
  a54=(a54*a09);
  a54=(a54*a12);
  a56=(a00*a01);
  a56=(a56*a13);
  a56=(a56*a08);
  a54=(a54+a56);
  a52=(a52*a54);
  a20=(a20+a52);
  a52=(a14*a01);
  a52=(a52*a38);
  a56=(a53*a17);
  a56=(a56*a05);
  a56=(a56*a09);
  a57=(a53*a17);
  a57=(a57*a04);
  a57=(a57*a08);
  a56=(a56+a57);
  a52=(a52*a56);
  a20=(a20+a52);
  a20=(a20/a23);
  a52=(a14*a15);
  a52=(a52*a01);
  a52=(a52*a08);
  a56=-2.5000000000000000e-01;
  a57=(a56*a17);
  a57=(a57*a21);
  a57=(a57*a08);
  a52=(a52+a57);
  a57=(a00*a01);
  a57=(a57*a19);
  a57=(a57*a22);
  a57=(a57*a08);
  a52=(a52+a57);
  a57=(a07*a54);
  a21=(a14*a01);
  a21=(a21*a13);
  a21=(a21*a08);
  a58=(a00*a01);
  a58=(a58*a09);
  a58=(a58*a12);
  a21=(a21+a58);
  a21=(a10*a21);
  a57=(a57+a21);
  a57=(a57*a28);
  a21=(a00*a01);
  a21=(a21*a09);
  a21=(a21*a13);
  a58=(a00*a01);
  a58=(a58*a08);
  a58=(a58*a12);
  a21=(a21+a58);
  a07=(a07*a21);
  a21=(a10*a51);
  a07=(a07+a21);
  a07=(a07*a44);
  a57=(a57+a07);
  a40=(a28*a40);
  a57=(a57-a40);
  a47=(a44*a47);
  a57=(a57-a47);
  a47=(a29*a51);
  a47=(a47*a50);
  a57=(a57+a47);
  a47=(a45*a54);
  a47=(a47*a31);
  a57=(a57+a47);
  a47=(a14*a01);
  a47=(a47*a38);
  a40=(a14*a01);
  a40=(a40*a49);
  a40=(a40*a09);
  a49=(a00*a01);
  a49=(a49*a55);
  a49=(a49*a08);
  a40=(a40+a49);
  a47=(a47*a40);
  a57=(a57+a47);
  a52=(a52-a57);
  a57=(a20*a16);
  a52=(a52-a57);
  a57=casadi_sq(a51);
  a57=(a57*a29);
  a47=casadi_sq(a54);
  a47=(a47*a45);
  a57=(a57+a47);
  a47=(a14*a01);
  a47=(a47*a38);
  a38=(a53*a17);
  a47=(a47*a38);
  a57=(a57+a47);
  a47=casadi_sq(a20);
  a47=(a47*a23);
  a57=(a57-a47);
  a47=(a52/a57);
  a54=(a42*a54);
  a24=(a24+a26);
  a26=(a29*a06);
  a24=(a24+a26);
  a51=(a51*a24);
  a54=(a54+a51);
  a18=(a42*a18);
  a41=(a41*a24);
  a18=(a18+a41);
  a18=(a18/a23);
  a41=(a18*a20);
  a41=(a41*a23);
  a54=(a54-a41);
  a54=(a54/a57);
  a41=(a06*a12);
  a51=arg[2]? arg[2][8] : 0;
  a51=(a51*a13);
  a51=(a41+a51);
  a15=(a15*a51);
  a19=(a19*a22);
  a43=(a43*a13);
  a41=(a41+a43);
  a25=(a25*a12);
  a41=(a41+a25);
  a19=(a19*a41);
  a15=(a15-a19);
  a19=(a27*a50);
  a42=(a42*a31);
  a19=(a19+a42);
  a28=(a28*a36);
  a19=(a19+a28);
  a44=(a44*a34);
  a19=(a19-a44);
  a29=(a29*a06);
  a29=(a29*a50);
  a19=(a19+a29);
  a15=(a15-a19);
  a16=(a18*a16);
  a15=(a15-a16);
  a52=(a54*a52);
  a15=(a15-a52);
  a52=arg[2]? arg[2][5] : 0;
  a16=arg[2]? arg[2][14] : 0;
  a52=(a52+a16);
  a27=(a27*a06);
  a52=(a52+a27);
  a24=(a06*a24);
  a52=(a52+a24);
  a24=casadi_sq(a18);
  a24=(a24*a23);
  a52=(a52-a24);
  a24=casadi_sq(a54);
  a24=(a24*a57);
  a52=(a52-a24);
  a15=(a15/a52);
  a24=(a54*a15);
  a47=(a47-a24);
  a24=(a20*a47);
  a48=(a48-a24);
  a24=(a18*a15);
  a48=(a48-a24);
  a48=(a11*a48);
  a24=(a00*a01);
  a24=(a24*a08);
  a47=(a24*a47);
  a48=(a48+a47);
  a47=(a06*a12);
  a27=(a47*a15);
  a48=(a48-a27);
  a02=(a02+a48);
  if (res[0]!=0) res[0][0]=a02;
  if (res[0]!=0) res[0][1]=a15;
  a48=(a14*a01);
  a27=arg[2]? arg[2][24] : 0;
  a16=casadi_sq(a46);
  a19=casadi_sq(a39);
  a19=(a16+a19);
  a29=(a27*a19);
  a50=1.;
  a44=casadi_sq(a39);
  a16=(a16/a44);
  a16=(a50+a16);
  a16=sqrt(a16);
  a44=(1./a16);
  a34=(a44/a39);
  a34=(a34*a46);
  a34=(a34*a13);
  a28=(a12/a16);
  a34=(a34-a28);
  a29=(a29*a34);
  a28=arg[2]? arg[2][25] : 0;
  a36=arg[1]? arg[1][0] : 0;
  a28=(a28+a36);
  a36=(a46/a39);
  a36=atan(a36);
  a28=(a28+a36);
  a29=(a29*a28);
  a42=arg[2]? arg[2][23] : 0;
  a31=arg[2]? arg[2][22] : 0;
  a41=casadi_sq(a28);
  a31=(a31*a41);
  a42=(a42+a31);
  a31=(a42*a19);
  a41=(a13/a16);
  a25=(a44/a39);
  a25=(a25*a46);
  a25=(a25*a12);
  a41=(a41+a25);
  a31=(a31*a41);
  a29=(a29-a31);
  a48=(a48*a29);
  a48=(a48*a05);
  a31=(a14*a01);
  a25=arg[2]? arg[2][28] : 0;
  a43=arg[1]? arg[1][1] : 0;
  a22=arg[2]? arg[2][16] : 0;
  a51=(a22*a13);
  a51=(a51-a47);
  a26=(a10*a51);
  a26=(a26+a35);
  a26=(a26+a37);
  a38=(a26*a13);
  a22=(a22*a12);
  a45=(a06*a13);
  a22=(a22+a45);
  a10=(a10*a22);
  a10=(a30+a10);
  a10=(a10+a32);
  a10=(a10+a33);
  a40=(a10*a12);
  a38=(a38+a40);
  a10=(a10*a13);
  a26=(a26*a12);
  a10=(a10-a26);
  a26=(a38/a10);
  a26=atan(a26);
  a43=(a43+a26);
  a26=(a25*a43);
  a40=casadi_sq(a38);
  a49=casadi_sq(a10);
  a49=(a40+a49);
  a26=(a26*a49);
  a55=casadi_sq(a10);
  a40=(a40/a55);
  a40=(a50+a40);
  a40=sqrt(a40);
  a55=(1./a40);
  a07=(a55/a10);
  a07=(a07*a38);
  a07=(a07*a13);
  a21=(a12/a40);
  a07=(a07-a21);
  a26=(a26*a07);
  a07=arg[2]? arg[2][27] : 0;
  a21=arg[2]? arg[2][26] : 0;
  a58=casadi_sq(a43);
  a21=(a21*a58);
  a07=(a07+a21);
  a21=(a07*a49);
  a58=(a13/a40);
  a59=(a55/a10);
  a59=(a59*a38);
  a59=(a59*a12);
  a58=(a58+a59);
  a21=(a21*a58);
  a26=(a26-a21);
  a31=(a31*a26);
  a31=(a31*a05);
  a48=(a48+a31);
  a31=(a00*a01);
  a42=(a42*a19);
  a16=(a12/a16);
  a44=(a44/a39);
  a44=(a44*a46);
  a44=(a44*a13);
  a16=(a16-a44);
  a42=(a42*a16);
  a27=(a27*a19);
  a27=(a27*a41);
  a27=(a27*a28);
  a42=(a42-a27);
  a31=(a31*a42);
  a31=(a31*a04);
  a48=(a48+a31);
  a31=(a00*a01);
  a07=(a07*a49);
  a40=(a12/a40);
  a55=(a55/a10);
  a55=(a55*a38);
  a55=(a55*a13);
  a40=(a40-a55);
  a07=(a07*a40);
  a25=(a25*a43);
  a25=(a25*a49);
  a25=(a25*a58);
  a07=(a07-a25);
  a31=(a31*a07);
  a31=(a31*a04);
  a48=(a48+a31);
  a31=(a56*a17);
  a25=arg[2]? arg[2][18] : 0;
  a58=arg[2]? arg[2][17] : 0;
  a49=(a30+a32);
  a43=(a49*a04);
  a40=(a00*a01);
  a40=(a40*a03);
  a40=(a40*a05);
  a40=(a40*a04);
  a43=(a43+a40);
  a49=(a49*a05);
  a40=(a14*a01);
  a40=(a40*a03);
  a03=casadi_sq(a04);
  a40=(a40*a03);
  a49=(a49+a40);
  a40=(a43/a49);
  a40=atan(a40);
  a40=casadi_sq(a40);
  a40=(a58*a40);
  a40=(a25+a40);
  a31=(a31*a40);
  a03=casadi_sq(a49);
  a55=casadi_sq(a43);
  a03=(a03+a55);
  a31=(a31*a03);
  a38=casadi_sq(a49);
  a55=(a55/a38);
  a55=(a50+a55);
  a55=sqrt(a55);
  a38=(a04/a55);
  a10=(1./a55);
  a27=(a10/a49);
  a27=(a27*a43);
  a27=(a27*a05);
  a38=(a38-a27);
  a31=(a31*a38);
  a31=(a31*a04);
  a48=(a48+a31);
  a31=(a56*a17);
  a35=(a35+a37);
  a37=(a35*a09);
  a30=(a30+a32);
  a30=(a30+a33);
  a33=(a30*a08);
  a37=(a37+a33);
  a30=(a30*a09);
  a35=(a35*a08);
  a30=(a30-a35);
  a35=(a37/a30);
  a35=atan(a35);
  a35=casadi_sq(a35);
  a58=(a58*a35);
  a25=(a25+a58);
  a31=(a31*a25);
  a58=casadi_sq(a37);
  a35=casadi_sq(a30);
  a35=(a58+a35);
  a31=(a31*a35);
  a33=casadi_sq(a30);
  a58=(a58/a33);
  a50=(a50+a58);
  a50=sqrt(a50);
  a58=(a08/a50);
  a33=(1./a50);
  a32=(a33/a30);
  a32=(a32*a37);
  a32=(a32*a09);
  a58=(a58-a32);
  a31=(a31*a58);
  a31=(a31*a04);
  a48=(a48+a31);
  a31=(a53*a17);
  a31=(a31*a40);
  a31=(a31*a03);
  a55=(a05/a55);
  a10=(a10/a49);
  a10=(a10*a43);
  a10=(a10*a04);
  a55=(a55+a10);
  a31=(a31*a55);
  a31=(a31*a05);
  a48=(a48-a31);
  a31=(a53*a17);
  a31=(a31*a25);
  a31=(a31*a35);
  a50=(a09/a50);
  a33=(a33/a30);
  a33=(a33*a37);
  a33=(a33*a08);
  a50=(a50+a33);
  a31=(a31*a50);
  a31=(a31*a05);
  a48=(a48-a31);
  a31=arg[2]? arg[2][29] : 0;
  a33=(a14*a31);
  a33=(a33*a01);
  a33=(a33*a19);
  a33=(a33*a34);
  a33=(a33*a36);
  a33=(a33*a05);
  a48=(a48+a33);
  a33=(a00*a31);
  a33=(a33*a01);
  a33=(a33*a19);
  a33=(a33*a41);
  a33=(a33*a36);
  a33=(a33*a04);
  a48=(a48-a33);
  a23=(a48/a23);
  a33=(a14*a01);
  a33=(a33*a29);
  a33=(a33*a09);
  a04=(a14*a01);
  a04=(a04*a26);
  a04=(a04*a09);
  a33=(a33+a04);
  a04=(a00*a01);
  a04=(a04*a42);
  a04=(a04*a08);
  a33=(a33+a04);
  a04=(a00*a01);
  a04=(a04*a07);
  a04=(a04*a08);
  a33=(a33+a04);
  a56=(a56*a17);
  a56=(a56*a25);
  a56=(a56*a35);
  a56=(a56*a58);
  a56=(a56*a08);
  a33=(a33+a56);
  a53=(a53*a17);
  a53=(a53*a25);
  a53=(a53*a35);
  a53=(a53*a50);
  a53=(a53*a09);
  a33=(a33-a53);
  a14=(a14*a31);
  a14=(a14*a01);
  a14=(a14*a19);
  a14=(a14*a34);
  a14=(a14*a36);
  a14=(a14*a09);
  a33=(a33+a14);
  a00=(a00*a31);
  a00=(a00*a01);
  a00=(a00*a19);
  a00=(a00*a41);
  a00=(a00*a36);
  a00=(a00*a08);
  a33=(a33-a00);
  a00=(a20*a48);
  a33=(a33-a00);
  a57=(a33/a57);
  a51=(a51*a07);
  a22=(a22*a26);
  a51=(a51+a22);
  a29=(a06*a29);
  a29=(a29*a13);
  a51=(a51+a29);
  a06=(a06*a42);
  a06=(a06*a12);
  a51=(a51-a06);
  a06=(a31*a19);
  a42=arg[2]? arg[2][30] : 0;
  a12=(a42*a12);
  a45=(a45-a12);
  a06=(a06*a45);
  a06=(a06*a34);
  a06=(a06*a36);
  a51=(a51+a06);
  a31=(a31*a19);
  a42=(a42*a13);
  a42=(a42+a47);
  a31=(a31*a42);
  a31=(a31*a41);
  a31=(a31*a36);
  a51=(a51+a31);
  a48=(a18*a48);
  a51=(a51-a48);
  a33=(a54*a33);
  a51=(a51-a33);
  a51=(a51/a52);
  a54=(a54*a51);
  a57=(a57-a54);
  a20=(a20*a57);
  a23=(a23-a20);
  a18=(a18*a51);
  a23=(a23-a18);
  a11=(a11*a23);
  a24=(a24*a57);
  a11=(a11+a24);
  a47=(a47*a51);
  a11=(a11-a47);
  if (res[1]!=0) res[1][0]=a11;
  if (res[1]!=0) res[1][1]=a51;
  a02=(a02+a11);
  if (res[2]!=0) res[2][0]=a02;
  a15=(a15+a51);
  if (res[2]!=0) res[2][1]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_lie(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_lie_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_lie_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_lie_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_lie_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_lie_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_lie_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_lie_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_lie_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_lie_name_out(casadi_int i) {
  switch (i) {
    case 0: return "H";
    case 1: return "G";
    case 2: return "phi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_lie_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_lie_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_lie_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_lie_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_T:(x[6],p[35])->(z[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[1]? arg[1][15] : 0;
  a1=arg[0]? arg[0][2] : 0;
  a2=cos(a1);
  a2=(a0*a2);
  a3=5.0000000000000000e-01;
  a4=arg[1]? arg[1][0] : 0;
  a5=(a3*a4);
  a6=arg[0]? arg[0][0] : 0;
  a7=cos(a6);
  a5=(a5*a7);
  a2=(a2+a5);
  a3=(a3*a4);
  a5=arg[0]? arg[0][1] : 0;
  a7=cos(a5);
  a3=(a3*a7);
  a2=(a2+a3);
  if (res[0]!=0) res[0][0]=a2;
  if (res[0]!=0) res[0][1]=a1;
  a2=-5.0000000000000000e-01;
  a3=(a2*a4);
  a7=arg[0]? arg[0][3] : 0;
  a3=(a3*a7);
  a6=sin(a6);
  a3=(a3*a6);
  a6=arg[0]? arg[0][5] : 0;
  a0=(a0*a6);
  a1=sin(a1);
  a0=(a0*a1);
  a3=(a3-a0);
  a2=(a2*a4);
  a4=arg[0]? arg[0][4] : 0;
  a2=(a2*a4);
  a5=sin(a5);
  a2=(a2*a5);
  a3=(a3+a2);
  if (res[0]!=0) res[0][2]=a3;
  if (res[0]!=0) res[0][3]=a6;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_T(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_T_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_T_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_T_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_T_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_T_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_T_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_T_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_T_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_T_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_T_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_T_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_T_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_T_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_energy:(x[6],p[35])->(kinetic,potential) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26;
  a00=5.0000000000000000e-01;
  a01=arg[0]? arg[0][5] : 0;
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
  a08=arg[1]? arg[1][15] : 0;
  a09=(a08*a01);
  a10=arg[0]? arg[0][2] : 0;
  a11=cos(a10);
  a09=(a09*a11);
  a09=(a07+a09);
  a12=arg[1]? arg[1][0] : 0;
  a13=(a00*a12);
  a14=arg[0]? arg[0][3] : 0;
  a13=(a13*a14);
  a15=arg[0]? arg[0][0] : 0;
  a16=cos(a15);
  a13=(a13*a16);
  a09=(a09+a13);
  a17=(a00*a12);
  a18=arg[0]? arg[0][4] : 0;
  a17=(a17*a18);
  a19=arg[0]? arg[0][1] : 0;
  a20=cos(a19);
  a17=(a17*a20);
  a09=(a09+a17);
  a21=(a09*a11);
  a22=-5.0000000000000000e-01;
  a23=(a22*a12);
  a23=(a23*a14);
  a15=sin(a15);
  a23=(a23*a15);
  a24=(a08*a01);
  a10=sin(a10);
  a24=(a24*a10);
  a24=(a23-a24);
  a25=(a22*a12);
  a25=(a25*a18);
  a19=sin(a19);
  a25=(a25*a19);
  a24=(a24+a25);
  a19=(a24*a10);
  a21=(a21-a19);
  a19=(a04*a21);
  a03=(a03+a19);
  a19=arg[1]? arg[1][13] : 0;
  a18=arg[1]? arg[1][6] : 0;
  a26=(a05*a18);
  a19=(a19-a26);
  a24=(a24*a11);
  a09=(a09*a10);
  a24=(a24+a09);
  a09=(a19*a24);
  a03=(a03+a09);
  a02=(a02*a03);
  a04=(a01*a04);
  a03=arg[1]? arg[1][10] : 0;
  a03=(a03+a05);
  a03=(a03*a21);
  a04=(a04+a03);
  a04=(a00*a04);
  a04=(a04*a21);
  a02=(a02+a04);
  a01=(a01*a19);
  a19=arg[1]? arg[1][12] : 0;
  a19=(a19+a05);
  a19=(a19*a24);
  a01=(a01+a19);
  a01=(a00*a01);
  a01=(a01*a24);
  a02=(a02+a01);
  a01=2.5000000000000000e-01;
  a24=(a01*a12);
  a19=arg[1]? arg[1][2] : 0;
  a04=arg[1]? arg[1][1] : 0;
  a19=(a19+a04);
  a24=(a24*a19);
  a21=(a07+a13);
  a21=casadi_sq(a21);
  a03=casadi_sq(a12);
  a09=(a01*a03);
  a14=casadi_sq(a14);
  a09=(a09*a14);
  a15=casadi_sq(a15);
  a09=(a09*a15);
  a21=(a21+a09);
  a24=(a24*a21);
  a02=(a02+a24);
  a01=(a01*a12);
  a01=(a01*a19);
  a23=(a23+a25);
  a23=casadi_sq(a23);
  a07=(a07+a13);
  a07=(a07+a17);
  a07=casadi_sq(a07);
  a23=(a23+a07);
  a01=(a01*a23);
  a02=(a02+a01);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[1]? arg[1][31] : 0;
  a05=(a02*a05);
  a18=(a18*a10);
  a08=(a08*a11);
  a18=(a18-a08);
  a06=(a06*a11);
  a18=(a18-a06);
  a06=(a22*a12);
  a06=(a06*a16);
  a18=(a18+a06);
  a22=(a22*a12);
  a22=(a22*a20);
  a18=(a18+a22);
  a05=(a05*a18);
  a18=arg[1]? arg[1][9] : 0;
  a20=arg[1]? arg[1][8] : 0;
  a20=(a20*a10);
  a20=(a20-a08);
  a20=(a20+a06);
  a20=(a20+a22);
  a18=(a18*a20);
  a05=(a05-a18);
  a00=(a00*a12);
  a02=(a02*a04);
  a04=arg[1]? arg[1][3] : 0;
  a02=(a02-a04);
  a00=(a00*a02);
  a06=(a06+a22);
  a00=(a00*a06);
  a05=(a05+a00);
  a00=-2.5000000000000000e-01;
  a00=(a00*a03);
  a00=(a00*a02);
  a00=(a00*a16);
  a05=(a05+a00);
  if (res[1]!=0) res[1][0]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_energy_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_energy_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_energy_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_energy_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_energy_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_energy_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_energy_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_energy_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_energy_name_out(casadi_int i) {
  switch (i) {
    case 0: return "kinetic";
    case 1: return "potential";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_energy_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_energy_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_energy_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_energy_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_flow:(x[6],p[35])->(vx[4]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[1]? arg[1][33] : 0;
  a01=5.0000000000000000e-01;
  a02=arg[1]? arg[1][0] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][3] : 0;
  a03=(a03*a04);
  a05=arg[0]? arg[0][0] : 0;
  a06=cos(a05);
  a03=(a03*a06);
  a07=(a00+a03);
  a07=(a07*a06);
  a06=(a01*a02);
  a06=(a06*a04);
  a05=sin(a05);
  a08=casadi_sq(a05);
  a06=(a06*a08);
  a07=(a07+a06);
  if (res[0]!=0) res[0][0]=a07;
  a07=(a00+a03);
  a01=(a01*a02);
  a06=arg[0]? arg[0][4] : 0;
  a01=(a01*a06);
  a08=arg[0]? arg[0][1] : 0;
  a09=cos(a08);
  a01=(a01*a09);
  a07=(a07+a01);
  a07=(a07*a09);
  a09=-5.0000000000000000e-01;
  a10=(a09*a02);
  a10=(a10*a04);
  a10=(a10*a05);
  a09=(a09*a02);
  a09=(a09*a06);
  a08=sin(a08);
  a09=(a09*a08);
  a06=(a10+a09);
  a06=(a06*a08);
  a07=(a07-a06);
  if (res[0]!=0) res[0][1]=a07;
  a07=arg[1]? arg[1][15] : 0;
  a06=arg[0]? arg[0][5] : 0;
  a08=(a07*a06);
  a02=arg[0]? arg[0][2] : 0;
  a05=cos(a02);
  a08=(a08*a05);
  a08=(a00+a08);
  a08=(a08+a03);
  a08=(a08+a01);
  a08=(a08*a05);
  a04=(a07*a06);
  a02=sin(a02);
  a04=(a04*a02);
  a04=(a10-a04);
  a04=(a04+a09);
  a04=(a04*a02);
  a08=(a08-a04);
  if (res[0]!=0) res[0][2]=a08;
  a08=arg[1]? arg[1][16] : 0;
  a04=(a08*a02);
  a11=(a07*a05);
  a04=(a04+a11);
  a04=(a06*a04);
  a00=(a00+a04);
  a00=(a00+a03);
  a00=(a00+a01);
  a00=(a00*a05);
  a08=(a08*a05);
  a07=(a07*a02);
  a08=(a08-a07);
  a06=(a06*a08);
  a06=(a06+a10);
  a06=(a06+a09);
  a06=(a06*a02);
  a00=(a00-a06);
  if (res[0]!=0) res[0][3]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_flow(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_flow_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_flow_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_flow_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_flow_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_flow_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_flow_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_flow_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_flow_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_flow_name_out(casadi_int i) {
  switch (i) {
    case 0: return "vx";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_flow_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_flow_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_flow_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_flow_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n2_tension:(x[6],u[2],p[35])->(T[2],F_tow[2],F_vehicle[2]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[2]? arg[2][11] : 0;
  a02=arg[2]? arg[2][4] : 0;
  a03=arg[2]? arg[2][7] : 0;
  a04=(a02*a03);
  a05=(a01+a04);
  a06=(a00*a05);
  a07=arg[2]? arg[2][10] : 0;
  a07=(a07+a02);
  a08=arg[2]? arg[2][33] : 0;
  a09=arg[2]? arg[2][15] : 0;
  a10=(a09*a00);
  a11=arg[0]? arg[0][2] : 0;
  a12=cos(a11);
  a10=(a10*a12);
  a10=(a08+a10);
  a13=5.0000000000000000e-01;
  a14=arg[2]? arg[2][0] : 0;
  a15=(a13*a14);
  a16=arg[0]? arg[0][3] : 0;
  a15=(a15*a16);
  a17=arg[0]? arg[0][0] : 0;
  a18=cos(a17);
  a15=(a15*a18);
  a10=(a10+a15);
  a19=(a13*a14);
  a20=arg[0]? arg[0][4] : 0;
  a19=(a19*a20);
  a21=arg[0]? arg[0][1] : 0;
  a22=cos(a21);
  a19=(a19*a22);
  a10=(a10+a19);
  a23=(a10*a12);
  a24=-5.0000000000000000e-01;
  a25=(a24*a14);
  a25=(a25*a16);
  a17=sin(a17);
  a25=(a25*a17);
  a26=(a09*a00);
  a11=sin(a11);
  a26=(a26*a11);
  a26=(a25-a26);
  a27=(a24*a14);
  a27=(a27*a20);
  a21=sin(a21);
  a27=(a27*a21);
  a26=(a26+a27);
  a28=(a26*a11);
  a29=(a23-a28);
  a30=(a07*a29);
  a06=(a06+a30);
  a30=(a16*a18);
  a30=(a30*a12);
  a31=(a16*a17);
  a31=(a31*a11);
  a30=(a30+a31);
  a30=(a06*a30);
  a31=arg[2]? arg[2][13] : 0;
  a32=arg[2]? arg[2][6] : 0;
  a33=(a02*a32);
  a31=(a31-a33);
  a33=(a00*a31);
  a34=arg[2]? arg[2][12] : 0;
  a34=(a34+a02);
  a35=(a26*a12);
  a36=(a10*a11);
  a35=(a35+a36);
  a36=(a34*a35);
  a33=(a33+a36);
  a36=(a16*a18);
  a36=(a36*a11);
  a37=(a16*a12);
  a37=(a37*a17);
  a36=(a36-a37);
  a36=(a33*a36);
  a30=(a30+a36);
  a36=arg[2]? arg[2][23] : 0;
  a37=arg[2]? arg[2][22] : 0;
  a38=arg[2]? arg[2][25] : 0;
  a39=arg[1]? arg[1][0] : 0;
  a38=(a38+a39);
  a39=(a35/a29);
  a39=atan(a39);
  a38=(a38+a39);
  a40=casadi_sq(a38);
  a37=(a37*a40);
  a36=(a36+a37);
  a37=casadi_sq(a35);
  a40=casadi_sq(a29);
  a40=(a37+a40);
  a41=(a36*a40);
  a42=1.;
  a43=casadi_sq(a29);
  a37=(a37/a43);
  a37=(a42+a37);
  a37=sqrt(a37);
  a43=(a11/a37);
  a44=(1./a37);
  a45=(a44/a29);
  a45=(a45*a35);
  a45=(a45*a12);
  a43=(a43-a45);
  a41=(a41*a43);
  a45=arg[2]? arg[2][24] : 0;
  a46=(a45*a40);
  a47=(a12/a37);
  a48=(a44/a29);
  a48=(a48*a35);
  a48=(a48*a11);
  a47=(a47+a48);
  a46=(a46*a47);
  a46=(a46*a38);
  a41=(a41-a46);
  a46=(a41*a18);
  a30=(a30+a46);
  a46=(a45*a40);
  a44=(a44/a29);
  a44=(a44*a35);
  a44=(a44*a12);
  a37=(a11/a37);
  a44=(a44-a37);
  a46=(a46*a44);
  a46=(a46*a38);
  a37=(a36*a40);
  a37=(a37*a47);
  a46=(a46-a37);
  a37=(a46*a17);
  a30=(a30+a37);
  a37=arg[2]? arg[2][27] : 0;
  a35=arg[2]? arg[2][26] : 0;
  a29=arg[1]? arg[1][1] : 0;
  a48=arg[2]? arg[2][16] : 0;
  a49=(a48*a12);
  a50=(a09*a11);
  a49=(a49-a50);
  a51=(a00*a49);
  a51=(a51+a25);
  a51=(a51+a27);
  a52=(a51*a12);
  a48=(a48*a11);
  a53=(a09*a12);
  a48=(a48+a53);
  a54=(a00*a48);
  a54=(a08+a54);
  a54=(a54+a15);
  a54=(a54+a19);
  a55=(a54*a11);
  a52=(a52+a55);
  a54=(a54*a12);
  a51=(a51*a11);
  a54=(a54-a51);
  a51=(a52/a54);
  a51=atan(a51);
  a29=(a29+a51);
  a51=casadi_sq(a29);
  a35=(a35*a51);
  a37=(a37+a35);
  a35=casadi_sq(a52);
  a51=casadi_sq(a54);
  a51=(a35+a51);
  a55=(a37*a51);
  a56=casadi_sq(a54);
  a35=(a35/a56);
  a35=(a42+a35);
  a35=sqrt(a35);
  a56=(a11/a35);
  a57=(1./a35);
  a58=(a57/a54);
  a58=(a58*a52);
  a58=(a58*a12);
  a56=(a56-a58);
  a55=(a55*a56);
  a58=arg[2]? arg[2][28] : 0;
  a59=(a58*a29);
  a59=(a59*a51);
  a60=(a12/a35);
  a61=(a57/a54);
  a61=(a61*a52);
  a61=(a61*a11);
  a60=(a60+a61);
  a59=(a59*a60);
  a55=(a55-a59);
  a59=(a55*a18);
  a30=(a30+a59);
  a59=(a58*a29);
  a59=(a59*a51);
  a57=(a57/a54);
  a57=(a57*a52);
  a57=(a57*a12);
  a35=(a11/a35);
  a57=(a57-a35);
  a59=(a59*a57);
  a35=(a37*a51);
  a35=(a35*a60);
  a59=(a59-a35);
  a35=(a59*a17);
  a30=(a30+a35);
  a35=arg[2]? arg[2][9] : 0;
  a52=(a35*a18);
  a30=(a30-a52);
  a52=(a18*a12);
  a54=(a17*a11);
  a52=(a52+a54);
  a54=(a16*a52);
  a61=(a18*a12);
  a62=(a17*a11);
  a61=(a61+a62);
  a61=(a00*a61);
  a54=(a54-a61);
  a54=(a54*a06);
  a30=(a30-a54);
  a54=(a18*a11);
  a61=(a12*a17);
  a54=(a54-a61);
  a54=(a16*a54);
  a61=(a12*a17);
  a62=(a18*a11);
  a61=(a61-a62);
  a62=(a00*a61);
  a54=(a54+a62);
  a54=(a54*a33);
  a30=(a30-a54);
  a54=(a09*a11);
  a62=arg[2]? arg[2][8] : 0;
  a62=(a62*a12);
  a62=(a54+a62);
  a62=(a35*a62);
  a63=arg[2]? arg[2][31] : 0;
  a64=(a63*a02);
  a32=(a32*a12);
  a54=(a54+a32);
  a03=(a03*a11);
  a54=(a54+a03);
  a64=(a64*a54);
  a62=(a62-a64);
  a64=arg[2]? arg[2][34] : 0;
  a54=(a64*a12);
  a03=(a13*a14);
  a03=(a03*a16);
  a03=(a03*a18);
  a03=(a03*a11);
  a32=(a24*a14);
  a32=(a32*a16);
  a32=(a32*a12);
  a32=(a32*a17);
  a03=(a03+a32);
  a32=(a16*a03);
  a65=(a54+a32);
  a66=(a13*a14);
  a66=(a66*a20);
  a66=(a66*a22);
  a66=(a66*a11);
  a67=(a24*a14);
  a67=(a67*a20);
  a67=(a67*a12);
  a67=(a67*a21);
  a66=(a66+a67);
  a67=(a20*a66);
  a65=(a65+a67);
  a26=(a26*a12);
  a10=(a10*a11);
  a26=(a26+a10);
  a10=(a00*a26);
  a65=(a65-a10);
  a68=(a05*a65);
  a69=(a64*a11);
  a70=(a24*a14);
  a70=(a70*a16);
  a70=(a70*a18);
  a70=(a70*a12);
  a71=(a24*a14);
  a71=(a71*a16);
  a71=(a71*a17);
  a71=(a71*a11);
  a70=(a70+a71);
  a71=(a16*a70);
  a72=(a69+a71);
  a73=(a24*a14);
  a73=(a73*a20);
  a73=(a73*a22);
  a73=(a73*a12);
  a74=(a24*a14);
  a74=(a74*a20);
  a74=(a74*a21);
  a74=(a74*a11);
  a73=(a73+a74);
  a74=(a20*a73);
  a72=(a72+a74);
  a23=(a23-a28);
  a28=(a09*a00);
  a75=casadi_sq(a12);
  a28=(a28*a75);
  a23=(a23-a28);
  a28=(a09*a00);
  a75=casadi_sq(a11);
  a28=(a28*a75);
  a23=(a23-a28);
  a28=(a00*a23);
  a72=(a72+a28);
  a75=(a31*a72);
  a68=(a68+a75);
  a26=(a06*a26);
  a68=(a68+a26);
  a23=(a33*a23);
  a68=(a68-a23);
  a23=(a07*a09);
  a23=(a23*a65);
  a68=(a68+a23);
  a62=(a62-a68);
  a68=(a13*a14);
  a68=(a68*a18);
  a68=(a68*a11);
  a23=(a24*a14);
  a23=(a23*a12);
  a23=(a23*a17);
  a68=(a68+a23);
  a23=(a31*a68);
  a26=(a13*a14);
  a26=(a26*a18);
  a26=(a26*a12);
  a75=(a13*a14);
  a75=(a75*a17);
  a75=(a75*a11);
  a26=(a26+a75);
  a01=(a01+a04);
  a04=(a07*a09);
  a01=(a01+a04);
  a04=(a26*a01);
  a23=(a23+a04);
  a04=casadi_sq(a26);
  a04=(a04*a07);
  a75=casadi_sq(a68);
  a75=(a75*a34);
  a04=(a04+a75);
  a75=arg[2]? arg[2][2] : 0;
  a76=arg[2]? arg[2][1] : 0;
  a75=(a75+a76);
  a77=(a14*a75);
  a78=2.5000000000000000e-01;
  a79=casadi_sq(a14);
  a80=(a78*a79);
  a77=(a77*a80);
  a04=(a04+a77);
  a23=(a23/a04);
  a77=(a13*a35);
  a77=(a77*a14);
  a77=(a77*a17);
  a80=(a24*a79);
  a76=(a63*a76);
  a81=arg[2]? arg[2][3] : 0;
  a76=(a76-a81);
  a80=(a80*a76);
  a80=(a80*a17);
  a77=(a77+a80);
  a80=(a24*a14);
  a80=(a80*a63);
  a80=(a80*a02);
  a80=(a80*a17);
  a77=(a77+a80);
  a80=(a16*a68);
  a81=(a13*a14);
  a81=(a81*a12);
  a81=(a81*a17);
  a82=(a24*a14);
  a82=(a82*a18);
  a82=(a82*a11);
  a81=(a81+a82);
  a81=(a00*a81);
  a80=(a80+a81);
  a80=(a80*a06);
  a81=(a24*a14);
  a81=(a81*a18);
  a81=(a81*a12);
  a82=(a24*a14);
  a82=(a82*a17);
  a82=(a82*a11);
  a81=(a81+a82);
  a81=(a16*a81);
  a82=(a00*a26);
  a81=(a81+a82);
  a81=(a81*a33);
  a80=(a80+a81);
  a03=(a06*a03);
  a80=(a80-a03);
  a70=(a33*a70);
  a80=(a80-a70);
  a70=(a07*a26);
  a70=(a70*a65);
  a80=(a80+a70);
  a70=(a34*a68);
  a70=(a70*a72);
  a80=(a80+a70);
  a70=(a13*a14);
  a70=(a70*a75);
  a03=(a13*a14);
  a81=(a24*a14);
  a82=casadi_sq(a16);
  a81=(a81*a82);
  a81=(a81*a17);
  a83=(a64+a81);
  a03=(a03*a83);
  a03=(a03*a18);
  a83=(a78*a79);
  a83=(a83*a82);
  a83=(a83*a18);
  a83=(a83*a17);
  a03=(a03+a83);
  a70=(a70*a03);
  a80=(a80+a70);
  a70=(a13*a14);
  a70=(a70*a75);
  a03=(a13*a14);
  a83=(a64+a81);
  a84=(a24*a14);
  a85=casadi_sq(a20);
  a84=(a84*a85);
  a84=(a84*a21);
  a83=(a83+a84);
  a03=(a03*a83);
  a03=(a03*a18);
  a86=(a24*a14);
  a87=(a24*a14);
  a87=(a87*a82);
  a87=(a87*a18);
  a82=(a24*a14);
  a82=(a82*a85);
  a82=(a82*a22);
  a85=(a87+a82);
  a86=(a86*a85);
  a86=(a86*a17);
  a03=(a03+a86);
  a70=(a70*a03);
  a80=(a80+a70);
  a77=(a77-a80);
  a80=(a23*a77);
  a62=(a62-a80);
  a80=(a13*a14);
  a80=(a80*a22);
  a80=(a80*a11);
  a70=(a24*a14);
  a70=(a70*a12);
  a70=(a70*a21);
  a80=(a80+a70);
  a70=(a31*a80);
  a03=(a13*a14);
  a03=(a03*a22);
  a03=(a03*a12);
  a86=(a13*a14);
  a86=(a86*a21);
  a86=(a86*a11);
  a03=(a03+a86);
  a86=(a03*a01);
  a70=(a70+a86);
  a86=(a07*a26);
  a86=(a86*a03);
  a88=(a34*a68);
  a88=(a88*a80);
  a86=(a86+a88);
  a88=(a13*a14);
  a88=(a88*a75);
  a89=(a78*a79);
  a89=(a89*a18);
  a89=(a89*a22);
  a90=(a78*a79);
  a90=(a90*a17);
  a90=(a90*a21);
  a89=(a89+a90);
  a88=(a88*a89);
  a86=(a86+a88);
  a86=(a86/a04);
  a88=(a23*a86);
  a88=(a88*a04);
  a70=(a70-a88);
  a88=casadi_sq(a03);
  a88=(a88*a07);
  a89=casadi_sq(a80);
  a89=(a89*a34);
  a88=(a88+a89);
  a89=(a13*a14);
  a89=(a89*a75);
  a90=(a78*a79);
  a89=(a89*a90);
  a88=(a88+a89);
  a89=casadi_sq(a86);
  a89=(a89*a04);
  a88=(a88-a89);
  a70=(a70/a88);
  a89=(a13*a35);
  a89=(a89*a14);
  a89=(a89*a21);
  a90=-2.5000000000000000e-01;
  a91=(a90*a79);
  a91=(a91*a76);
  a91=(a91*a21);
  a89=(a89+a91);
  a91=(a24*a14);
  a91=(a91*a63);
  a91=(a91*a02);
  a91=(a91*a21);
  a89=(a89+a91);
  a91=(a20*a80);
  a92=(a13*a14);
  a92=(a92*a12);
  a92=(a92*a21);
  a93=(a24*a14);
  a93=(a93*a22);
  a93=(a93*a11);
  a92=(a92+a93);
  a92=(a00*a92);
  a91=(a91+a92);
  a91=(a91*a06);
  a92=(a24*a14);
  a92=(a92*a22);
  a92=(a92*a12);
  a93=(a24*a14);
  a93=(a93*a21);
  a93=(a93*a11);
  a92=(a92+a93);
  a92=(a20*a92);
  a93=(a00*a03);
  a92=(a92+a93);
  a92=(a92*a33);
  a91=(a91+a92);
  a66=(a06*a66);
  a91=(a91-a66);
  a73=(a33*a73);
  a91=(a91-a73);
  a73=(a07*a03);
  a73=(a73*a65);
  a91=(a91+a73);
  a73=(a34*a80);
  a73=(a73*a72);
  a91=(a91+a73);
  a73=(a13*a14);
  a73=(a73*a75);
  a72=(a13*a14);
  a72=(a72*a83);
  a72=(a72*a22);
  a83=(a24*a14);
  a83=(a83*a85);
  a83=(a83*a21);
  a72=(a72+a83);
  a73=(a73*a72);
  a91=(a91+a73);
  a89=(a89-a91);
  a91=(a86*a77);
  a89=(a89-a91);
  a91=(a70*a89);
  a62=(a62-a91);
  a91=arg[2]? arg[2][5] : 0;
  a73=arg[2]? arg[2][14] : 0;
  a91=(a91+a73);
  a73=(a05*a09);
  a91=(a91+a73);
  a01=(a09*a01);
  a91=(a91+a01);
  a01=casadi_sq(a23);
  a01=(a01*a04);
  a91=(a91-a01);
  a01=casadi_sq(a70);
  a01=(a01*a88);
  a91=(a91-a01);
  a62=(a62/a91);
  a49=(a49*a55);
  a48=(a48*a59);
  a49=(a49+a48);
  a48=(a09*a46);
  a48=(a48*a12);
  a49=(a49+a48);
  a48=(a09*a41);
  a48=(a48*a11);
  a49=(a49-a48);
  a48=arg[2]? arg[2][29] : 0;
  a01=(a48*a40);
  a73=arg[2]? arg[2][30] : 0;
  a72=(a73*a11);
  a53=(a53-a72);
  a01=(a01*a53);
  a01=(a01*a44);
  a01=(a01*a39);
  a49=(a49+a01);
  a01=(a48*a40);
  a73=(a73*a12);
  a73=(a73+a50);
  a01=(a01*a73);
  a01=(a01*a47);
  a01=(a01*a39);
  a49=(a49+a01);
  a01=(a13*a14);
  a01=(a01*a46);
  a01=(a01*a18);
  a73=(a13*a14);
  a73=(a73*a59);
  a73=(a73*a18);
  a01=(a01+a73);
  a73=(a24*a14);
  a73=(a73*a41);
  a73=(a73*a17);
  a01=(a01+a73);
  a73=(a24*a14);
  a73=(a73*a55);
  a73=(a73*a17);
  a01=(a01+a73);
  a73=(a90*a79);
  a50=arg[2]? arg[2][18] : 0;
  a53=arg[2]? arg[2][17] : 0;
  a72=(a08+a15);
  a83=(a72*a17);
  a85=(a24*a14);
  a85=(a85*a16);
  a85=(a85*a18);
  a85=(a85*a17);
  a83=(a83+a85);
  a72=(a72*a18);
  a85=(a13*a14);
  a85=(a85*a16);
  a16=casadi_sq(a17);
  a85=(a85*a16);
  a72=(a72+a85);
  a85=(a83/a72);
  a85=atan(a85);
  a85=casadi_sq(a85);
  a85=(a53*a85);
  a85=(a50+a85);
  a73=(a73*a85);
  a16=casadi_sq(a72);
  a65=casadi_sq(a83);
  a16=(a16+a65);
  a73=(a73*a16);
  a66=casadi_sq(a72);
  a65=(a65/a66);
  a65=(a42+a65);
  a65=sqrt(a65);
  a66=(a17/a65);
  a92=(1./a65);
  a93=(a92/a72);
  a93=(a93*a83);
  a93=(a93*a18);
  a66=(a66-a93);
  a73=(a73*a66);
  a73=(a73*a17);
  a01=(a01+a73);
  a73=(a90*a79);
  a25=(a25+a27);
  a27=(a25*a22);
  a08=(a08+a15);
  a08=(a08+a19);
  a19=(a08*a21);
  a27=(a27+a19);
  a08=(a08*a22);
  a25=(a25*a21);
  a08=(a08-a25);
  a25=(a27/a08);
  a25=atan(a25);
  a25=casadi_sq(a25);
  a53=(a53*a25);
  a50=(a50+a53);
  a73=(a73*a50);
  a53=casadi_sq(a27);
  a25=casadi_sq(a08);
  a25=(a53+a25);
  a73=(a73*a25);
  a19=casadi_sq(a08);
  a53=(a53/a19);
  a42=(a42+a53);
  a42=sqrt(a42);
  a53=(a21/a42);
  a19=(1./a42);
  a15=(a19/a08);
  a15=(a15*a27);
  a15=(a15*a22);
  a53=(a53-a15);
  a73=(a73*a53);
  a73=(a73*a17);
  a01=(a01+a73);
  a73=(a78*a79);
  a73=(a73*a85);
  a73=(a73*a16);
  a65=(a18/a65);
  a92=(a92/a72);
  a92=(a92*a83);
  a92=(a92*a17);
  a65=(a65+a92);
  a73=(a73*a65);
  a73=(a73*a18);
  a01=(a01-a73);
  a73=(a78*a79);
  a73=(a73*a50);
  a73=(a73*a25);
  a42=(a22/a42);
  a19=(a19/a08);
  a19=(a19*a27);
  a19=(a19*a21);
  a42=(a42+a19);
  a73=(a73*a42);
  a73=(a73*a18);
  a01=(a01-a73);
  a73=(a13*a48);
  a73=(a73*a14);
  a73=(a73*a40);
  a73=(a73*a44);
  a73=(a73*a39);
  a73=(a73*a18);
  a01=(a01+a73);
  a73=(a24*a48);
  a73=(a73*a14);
  a73=(a73*a40);
  a73=(a73*a47);
  a73=(a73*a39);
  a73=(a73*a17);
  a01=(a01-a73);
  a73=(a23*a01);
  a49=(a49-a73);
  a73=(a13*a14);
  a73=(a73*a46);
  a73=(a73*a22);
  a19=(a13*a14);
  a19=(a19*a59);
  a19=(a19*a22);
  a73=(a73+a19);
  a19=(a24*a14);
  a19=(a19*a41);
  a19=(a19*a21);
  a73=(a73+a19);
  a19=(a24*a14);
  a19=(a19*a55);
  a19=(a19*a21);
  a73=(a73+a19);
  a90=(a90*a79);
  a90=(a90*a50);
  a90=(a90*a25);
  a90=(a90*a53);
  a90=(a90*a21);
  a73=(a73+a90);
  a78=(a78*a79);
  a78=(a78*a50);
  a78=(a78*a25);
  a78=(a78*a42);
  a78=(a78*a22);
  a73=(a73-a78);
  a78=(a13*a48);
  a78=(a78*a14);
  a78=(a78*a40);
  a78=(a78*a44);
  a78=(a78*a39);
  a78=(a78*a22);
  a73=(a73+a78);
  a78=(a24*a48);
  a78=(a78*a14);
  a78=(a78*a40);
  a78=(a78*a47);
  a78=(a78*a39);
  a78=(a78*a21);
  a73=(a73-a78);
  a78=(a86*a01);
  a73=(a73-a78);
  a78=(a70*a73);
  a49=(a49-a78);
  a49=(a49/a91);
  a91=(a62+a49);
  a05=(a91*a05);
  a54=(a54+a32);
  a54=(a54+a67);
  a54=(a54-a10);
  a77=(a77/a04);
  a89=(a89/a88);
  a10=(a70*a62);
  a89=(a89-a10);
  a10=(a86*a89);
  a77=(a77-a10);
  a62=(a23*a62);
  a77=(a77-a62);
  a01=(a01/a04);
  a73=(a73/a88);
  a70=(a70*a49);
  a73=(a73-a70);
  a86=(a86*a73);
  a01=(a01-a86);
  a23=(a23*a49);
  a01=(a01-a23);
  a77=(a77+a01);
  a26=(a77*a26);
  a54=(a54+a26);
  a89=(a89+a73);
  a03=(a89*a03);
  a54=(a54+a03);
  a09=(a91*a09);
  a54=(a54+a09);
  a07=(a07*a54);
  a05=(a05+a07);
  a61=(a05*a61);
  a30=(a30-a61);
  a91=(a91*a31);
  a69=(a69+a71);
  a69=(a69+a74);
  a69=(a69+a28);
  a68=(a77*a68);
  a69=(a69+a68);
  a80=(a89*a80);
  a69=(a69+a80);
  a34=(a34*a69);
  a91=(a91+a34);
  a52=(a91*a52);
  a30=(a30-a52);
  a52=(a14*a76);
  a52=(a52*a18);
  a30=(a30+a52);
  a52=(a63*a02);
  a52=(a52*a18);
  a30=(a30+a52);
  a52=(a24*a14);
  a52=(a52*a75);
  a34=(a24*a14);
  a34=(a34*a77);
  a34=(a34*a17);
  a69=(a34+a87);
  a69=(a69*a18);
  a80=(a13*a14);
  a80=(a80*a77);
  a80=(a80*a18);
  a77=(a64+a80);
  a77=(a77+a81);
  a77=(a77*a17);
  a69=(a69+a77);
  a52=(a52*a69);
  a30=(a30+a52);
  a52=(a24*a14);
  a52=(a52*a75);
  a69=(a24*a14);
  a69=(a69*a89);
  a69=(a69*a21);
  a34=(a34+a69);
  a34=(a34+a87);
  a34=(a34+a82);
  a82=(a34*a18);
  a64=(a64+a80);
  a80=(a13*a14);
  a80=(a80*a89);
  a80=(a80*a22);
  a64=(a64+a80);
  a64=(a64+a81);
  a64=(a64+a84);
  a84=(a64*a17);
  a82=(a82+a84);
  a52=(a52*a82);
  a30=(a30+a52);
  a52=(a48*a40);
  a52=(a52*a47);
  a52=(a52*a39);
  a52=(a52*a18);
  a30=(a30-a52);
  a52=(a48*a40);
  a52=(a52*a44);
  a52=(a52*a39);
  a52=(a52*a17);
  a30=(a30+a52);
  a52=(a13*a14);
  a52=(a52*a85);
  a52=(a52*a16);
  a52=(a52*a66);
  a52=(a52*a18);
  a30=(a30+a52);
  a52=(a13*a14);
  a52=(a52*a85);
  a52=(a52*a16);
  a52=(a52*a65);
  a52=(a52*a17);
  a30=(a30-a52);
  a52=(a13*a14);
  a52=(a52*a50);
  a52=(a52*a25);
  a52=(a52*a53);
  a52=(a52*a18);
  a30=(a30+a52);
  a52=(a13*a14);
  a52=(a52*a50);
  a52=(a52*a25);
  a52=(a52*a42);
  a52=(a52*a17);
  a30=(a30-a52);
  if (res[0]!=0) res[0][0]=a30;
  a52=(a20*a22);
  a52=(a52*a12);
  a65=(a20*a21);
  a65=(a65*a11);
  a52=(a52+a65);
  a52=(a06*a52);
  a65=(a20*a22);
  a65=(a65*a11);
  a16=(a20*a12);
  a16=(a16*a21);
  a65=(a65-a16);
  a65=(a33*a65);
  a52=(a52+a65);
  a41=(a41*a22);
  a52=(a52+a41);
  a46=(a46*a21);
  a52=(a52+a46);
  a55=(a55*a22);
  a52=(a52+a55);
  a59=(a59*a21);
  a52=(a52+a59);
  a59=(a35*a22);
  a52=(a52-a59);
  a59=(a22*a12);
  a55=(a21*a11);
  a59=(a59+a55);
  a55=(a20*a59);
  a46=(a22*a12);
  a41=(a21*a11);
  a46=(a46+a41);
  a46=(a00*a46);
  a55=(a55-a46);
  a55=(a55*a06);
  a52=(a52-a55);
  a55=(a22*a11);
  a46=(a12*a21);
  a55=(a55-a46);
  a20=(a20*a55);
  a55=(a12*a21);
  a46=(a22*a11);
  a55=(a55-a46);
  a46=(a00*a55);
  a20=(a20+a46);
  a20=(a20*a33);
  a52=(a52-a20);
  a55=(a05*a55);
  a52=(a52-a55);
  a59=(a91*a59);
  a52=(a52-a59);
  a59=(a63*a02);
  a59=(a59*a22);
  a52=(a52+a59);
  a59=(a13*a14);
  a59=(a59*a76);
  a59=(a59*a22);
  a52=(a52+a59);
  a24=(a24*a14);
  a24=(a24*a75);
  a34=(a34*a22);
  a64=(a64*a21);
  a34=(a34+a64);
  a24=(a24*a34);
  a52=(a52+a24);
  a24=(a48*a40);
  a24=(a24*a47);
  a24=(a24*a39);
  a24=(a24*a22);
  a52=(a52-a24);
  a24=(a48*a40);
  a24=(a24*a44);
  a24=(a24*a39);
  a24=(a24*a21);
  a52=(a52+a24);
  a24=(a13*a14);
  a24=(a24*a50);
  a24=(a24*a25);
  a24=(a24*a53);
  a24=(a24*a22);
  a52=(a52+a24);
  a13=(a13*a14);
  a13=(a13*a50);
  a13=(a13*a25);
  a13=(a13*a42);
  a13=(a13*a21);
  a52=(a52-a13);
  if (res[0]!=0) res[0][1]=a52;
  a17=(a30*a17);
  if (res[1]!=0) res[1][0]=a17;
  a30=(a30*a18);
  if (res[1]!=0) res[1][1]=a30;
  a30=(a05*a12);
  a18=(a91*a11);
  a30=(a30+a18);
  a18=(a00*a33);
  a18=(a18*a12);
  a30=(a30+a18);
  a18=(a00*a06);
  a18=(a18*a11);
  a30=(a30-a18);
  a18=(a36*a40);
  a18=(a18*a47);
  a30=(a30+a18);
  a18=(a37*a51);
  a18=(a18*a60);
  a30=(a30+a18);
  a18=(a45*a40);
  a18=(a18*a44);
  a18=(a18*a38);
  a30=(a30-a18);
  a18=(a58*a29);
  a18=(a18*a51);
  a18=(a18*a57);
  a30=(a30-a18);
  a18=(a48*a40);
  a18=(a18*a44);
  a18=(a18*a39);
  a30=(a30-a18);
  if (res[2]!=0) res[2][0]=a30;
  a91=(a91*a12);
  a35=(a35+a91);
  a63=(a63*a02);
  a35=(a35-a63);
  a05=(a05*a11);
  a35=(a35-a05);
  a06=(a00*a06);
  a06=(a06*a12);
  a35=(a35-a06);
  a00=(a00*a33);
  a00=(a00*a11);
  a35=(a35-a00);
  a36=(a36*a40);
  a36=(a36*a43);
  a35=(a35-a36);
  a37=(a37*a51);
  a37=(a37*a56);
  a35=(a35-a37);
  a45=(a45*a40);
  a45=(a45*a47);
  a45=(a45*a38);
  a35=(a35+a45);
  a58=(a58*a29);
  a58=(a58*a51);
  a58=(a58*a60);
  a35=(a35+a58);
  a48=(a48*a40);
  a48=(a48*a47);
  a48=(a48*a39);
  a35=(a35+a48);
  if (res[2]!=0) res[2][1]=a35;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_tension(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n2_tension_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n2_tension_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_tension_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n2_tension_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_tension_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n2_tension_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n2_tension_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_tension_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n2_tension_name_out(casadi_int i) {
  switch (i) {
    case 0: return "T";
    case 1: return "F_tow";
    case 2: return "F_vehicle";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_tension_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n2_tension_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n2_tension_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n2_tension_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


