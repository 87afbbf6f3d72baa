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
static const casadi_int casadi_s2[3] = {40, 1, 1};
static const casadi_int casadi_s3[3] = {3, 3, 1};
static const casadi_int casadi_s4[3] = {3, 1, 1};
static const casadi_int casadi_s5[3] = {4, 1, 1};
static const casadi_int casadi_s6[3] = {1, 1, 1};

/* tuv_n2_ode:(x[6],u[2],p[40])->(xdot[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63;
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
  a26=arg[2]? arg[2][35] : 0;
  a27=(a25-a26);
  a28=arg[2]? arg[2][15] : 0;
  a29=(a28*a02);
  a29=(a29*a16);
  a27=(a27+a29);
  a30=(a03*a06);
  a30=(a30*a00);
  a30=(a30*a07);
  a27=(a27+a30);
  a31=(a03*a06);
  a31=(a31*a01);
  a32=arg[0]? arg[0][1] : 0;
  a33=cos(a32);
  a31=(a31*a33);
  a27=(a27+a31);
  a34=(a27*a16);
  a35=arg[2]? arg[2][38] : 0;
  a36=(a28*a02);
  a36=(a36*a17);
  a36=(a35-a36);
  a37=(a09*a06);
  a37=(a37*a00);
  a37=(a37*a08);
  a36=(a36+a37);
  a38=(a09*a06);
  a38=(a38*a01);
  a32=sin(a32);
  a38=(a38*a32);
  a36=(a36+a38);
  a39=(a36*a17);
  a40=(a34-a39);
  a40=(a24*a40);
  a23=(a23+a40);
  a18=(a18*a23);
  a40=(a09*a06);
  a40=(a40*a07);
  a40=(a40*a16);
  a41=(a09*a06);
  a41=(a41*a08);
  a41=(a41*a17);
  a40=(a40+a41);
  a40=(a00*a40);
  a41=(a03*a06);
  a41=(a41*a07);
  a41=(a41*a16);
  a42=(a03*a06);
  a42=(a42*a08);
  a42=(a42*a17);
  a41=(a41+a42);
  a42=(a02*a41);
  a40=(a40+a42);
  a42=arg[2]? arg[2][13] : 0;
  a43=arg[2]? arg[2][6] : 0;
  a44=(a15*a43);
  a42=(a42-a44);
  a44=(a02*a42);
  a45=arg[2]? arg[2][12] : 0;
  a45=(a45+a15);
  a46=(a36*a16);
  a47=(a27*a17);
  a47=(a46+a47);
  a47=(a45*a47);
  a44=(a44+a47);
  a40=(a40*a44);
  a18=(a18+a40);
  a40=(a03*a06);
  a40=(a40*a00);
  a40=(a40*a07);
  a40=(a40*a17);
  a47=(a09*a06);
  a47=(a47*a00);
  a47=(a47*a16);
  a47=(a47*a08);
  a40=(a40+a47);
  a47=(a23*a40);
  a18=(a18-a47);
  a47=(a09*a06);
  a47=(a47*a00);
  a47=(a47*a07);
  a47=(a47*a16);
  a48=(a09*a06);
  a48=(a48*a00);
  a48=(a48*a08);
  a48=(a48*a17);
  a47=(a47+a48);
  a48=(a44*a47);
  a18=(a18-a48);
  a48=(a24*a41);
  a49=arg[2]? arg[2][34] : 0;
  a50=(a49*a16);
  a40=(a00*a40);
  a50=(a50+a40);
  a40=(a03*a06);
  a40=(a40*a01);
  a40=(a40*a33);
  a40=(a40*a17);
  a51=(a09*a06);
  a51=(a51*a01);
  a51=(a51*a16);
  a51=(a51*a32);
  a40=(a40+a51);
  a51=(a01*a40);
  a50=(a50+a51);
  a36=(a36*a16);
  a27=(a27*a17);
  a36=(a36+a27);
  a27=(a02*a36);
  a50=(a50-a27);
  a27=arg[2]? arg[2][39] : 0;
  a51=(a27*a17);
  a50=(a50-a51);
  a48=(a48*a50);
  a18=(a18+a48);
  a48=(a45*a11);
  a51=(a49*a17);
  a47=(a00*a47);
  a51=(a51+a47);
  a47=(a09*a06);
  a47=(a47*a01);
  a47=(a47*a33);
  a47=(a47*a16);
  a52=(a09*a06);
  a52=(a52*a01);
  a52=(a52*a32);
  a52=(a52*a17);
  a47=(a47+a52);
  a52=(a01*a47);
  a51=(a51+a52);
  a34=(a34-a39);
  a52=(a28*a02);
  a53=casadi_sq(a16);
  a52=(a52*a53);
  a34=(a34-a52);
  a52=(a28*a02);
  a53=casadi_sq(a17);
  a52=(a52*a53);
  a34=(a34-a52);
  a52=(a02*a34);
  a51=(a51+a52);
  a52=(a27*a16);
  a51=(a51+a52);
  a48=(a48*a51);
  a18=(a18+a48);
  a48=(a03*a06);
  a52=arg[2]? arg[2][2] : 0;
  a52=(a52+a13);
  a48=(a48*a52);
  a13=(a03*a06);
  a53=(a09*a06);
  a00=casadi_sq(a00);
  a53=(a53*a00);
  a53=(a53*a08);
  a54=(a49+a53);
  a13=(a13*a54);
  a13=(a13*a07);
  a54=(a09*a06);
  a55=(a09*a06);
  a55=(a55*a00);
  a55=(a55*a07);
  a00=(a27+a55);
  a54=(a54*a00);
  a54=(a54*a08);
  a13=(a13+a54);
  a48=(a48*a13);
  a18=(a18+a48);
  a48=(a03*a06);
  a48=(a48*a52);
  a13=(a03*a06);
  a49=(a49+a53);
  a53=(a09*a06);
  a54=casadi_sq(a01);
  a53=(a53*a54);
  a53=(a53*a32);
  a49=(a49+a53);
  a13=(a13*a49);
  a13=(a13*a07);
  a53=(a09*a06);
  a27=(a27+a55);
  a55=(a09*a06);
  a55=(a55*a54);
  a55=(a55*a33);
  a27=(a27+a55);
  a53=(a53*a27);
  a53=(a53*a08);
  a13=(a13+a53);
  a48=(a48*a13);
  a18=(a18+a48);
  a05=(a05-a18);
  a18=casadi_sq(a41);
  a18=(a18*a24);
  a48=casadi_sq(a11);
  a48=(a48*a45);
  a18=(a18+a48);
  a48=(a06*a52);
  a13=2.5000000000000000e-01;
  a53=(a13*a10);
  a48=(a48*a53);
  a18=(a18+a48);
  a48=(a05/a18);
  a53=(a24*a41);
  a55=(a03*a06);
  a55=(a55*a33);
  a55=(a55*a16);
  a54=(a03*a06);
  a54=(a54*a32);
  a54=(a54*a17);
  a55=(a55+a54);
  a53=(a53*a55);
  a54=(a45*a11);
  a00=(a03*a06);
  a00=(a00*a33);
  a00=(a00*a17);
  a56=(a09*a06);
  a56=(a56*a16);
  a56=(a56*a32);
  a00=(a00+a56);
  a54=(a54*a00);
  a53=(a53+a54);
  a54=(a03*a06);
  a54=(a54*a52);
  a56=(a13*a10);
  a56=(a56*a07);
  a56=(a56*a33);
  a57=(a13*a10);
  a57=(a57*a08);
  a57=(a57*a32);
  a56=(a56+a57);
  a54=(a54*a56);
  a53=(a53+a54);
  a53=(a53/a18);
  a54=(a03*a04);
  a54=(a54*a06);
  a54=(a54*a32);
  a56=-2.5000000000000000e-01;
  a57=(a56*a10);
  a57=(a57*a14);
  a57=(a57*a32);
  a54=(a54+a57);
  a57=(a09*a06);
  a57=(a57*a12);
  a57=(a57*a15);
  a57=(a57*a32);
  a54=(a54+a57);
  a57=(a01*a00);
  a14=(a03*a06);
  a14=(a14*a16);
  a14=(a14*a32);
  a58=(a09*a06);
  a58=(a58*a33);
  a58=(a58*a17);
  a14=(a14+a58);
  a14=(a02*a14);
  a57=(a57+a14);
  a57=(a57*a23);
  a14=(a09*a06);
  a14=(a14*a33);
  a14=(a14*a16);
  a58=(a09*a06);
  a58=(a58*a32);
  a58=(a58*a17);
  a14=(a14+a58);
  a01=(a01*a14);
  a14=(a02*a55);
  a01=(a01+a14);
  a01=(a01*a44);
  a57=(a57+a01);
  a40=(a23*a40);
  a57=(a57-a40);
  a47=(a44*a47);
  a57=(a57-a47);
  a47=(a24*a55);
  a47=(a47*a50);
  a57=(a57+a47);
  a47=(a45*a00);
  a47=(a47*a51);
  a57=(a57+a47);
  a47=(a03*a06);
  a47=(a47*a52);
  a40=(a03*a06);
  a40=(a40*a49);
  a40=(a40*a33);
  a49=(a09*a06);
  a49=(a49*a27);
  a49=(a49*a32);
  a40=(a40+a49);
  a47=(a47*a40);
  a57=(a57+a47);
  a54=(a54-a57);
  a57=(a53*a05);
  a54=(a54-a57);
  a57=casadi_sq(a55);
  a57=(a57*a24);
  a47=casadi_sq(a00);
  a47=(a47*a45);
  a57=(a57+a47);
  a47=(a03*a06);
  a47=(a47*a52);
  a52=(a13*a10);
  a47=(a47*a52);
  a57=(a57+a47);
  a47=casadi_sq(a53);
  a47=(a47*a18);
  a57=(a57-a47);
  a47=(a54/a57);
  a00=(a42*a00);
  a19=(a19+a21);
  a21=(a24*a28);
  a19=(a19+a21);
  a55=(a55*a19);
  a00=(a00+a55);
  a11=(a42*a11);
  a41=(a41*a19);
  a11=(a11+a41);
  a11=(a11/a18);
  a41=(a11*a53);
  a41=(a41*a18);
  a00=(a00-a41);
  a00=(a00/a57);
  a41=(a28*a17);
  a55=arg[2]? arg[2][8] : 0;
  a55=(a55*a16);
  a55=(a41+a55);
  a04=(a04*a55);
  a12=(a12*a15);
  a43=(a43*a16);
  a41=(a41+a43);
  a20=(a20*a17);
  a41=(a41+a20);
  a12=(a12*a41);
  a04=(a04-a12);
  a12=(a22*a50);
  a42=(a42*a51);
  a12=(a12+a42);
  a23=(a23*a36);
  a12=(a12+a23);
  a44=(a44*a34);
  a12=(a12-a44);
  a24=(a24*a28);
  a24=(a24*a50);
  a12=(a12+a24);
  a04=(a04-a12);
  a05=(a11*a05);
  a04=(a04-a05);
  a54=(a00*a54);
  a04=(a04-a54);
  a54=arg[2]? arg[2][5] : 0;
  a05=arg[2]? arg[2][14] : 0;
  a54=(a54+a05);
  a22=(a22*a28);
  a54=(a54+a22);
  a19=(a28*a19);
  a54=(a54+a19);
  a19=casadi_sq(a11);
  a19=(a19*a18);
  a54=(a54-a19);
  a19=casadi_sq(a00);
  a19=(a19*a57);
  a54=(a54-a19);
  a04=(a04/a54);
  a19=(a00*a04);
  a47=(a47-a19);
  a19=(a53*a47);
  a48=(a48-a19);
  a19=(a11*a04);
  a48=(a48-a19);
  a19=(a03*a06);
  a22=arg[2]? arg[2][24] : 0;
  a05=(a25-a26);
  a12=arg[2]? arg[2][36] : 0;
  a24=arg[2]? arg[2][37] : 0;
  a50=(a28*a16);
  a44=(a24+a50);
  a34=(a03*a06);
  a34=(a34*a07);
  a44=(a44+a34);
  a23=(a03*a06);
  a23=(a23*a33);
  a44=(a44+a23);
  a44=(a12*a44);
  a05=(a05-a44);
  a05=(a05+a29);
  a05=(a05+a30);
  a05=(a05+a31);
  a29=(a05*a17);
  a46=(a46+a29);
  a29=casadi_sq(a46);
  a05=(a05*a16);
  a05=(a05-a39);
  a39=casadi_sq(a05);
  a39=(a29+a39);
  a44=(a22*a39);
  a36=1.;
  a42=casadi_sq(a05);
  a29=(a29/a42);
  a29=(a36+a29);
  a29=sqrt(a29);
  a42=(1./a29);
  a51=(a42/a05);
  a51=(a51*a46);
  a51=(a51*a16);
  a41=(a17/a29);
  a51=(a51-a41);
  a44=(a44*a51);
  a41=arg[2]? arg[2][25] : 0;
  a20=arg[1]? arg[1][0] : 0;
  a41=(a41+a20);
  a20=(a46/a05);
  a20=atan(a20);
  a41=(a41+a20);
  a44=(a44*a41);
  a43=arg[2]? arg[2][23] : 0;
  a15=arg[2]? arg[2][22] : 0;
  a55=casadi_sq(a41);
  a15=(a15*a55);
  a43=(a43+a15);
  a15=(a43*a39);
  a55=(a16/a29);
  a21=(a42/a05);
  a21=(a21*a46);
  a21=(a21*a17);
  a55=(a55+a21);
  a15=(a15*a55);
  a44=(a44-a15);
  a19=(a19*a44);
  a19=(a19*a07);
  a15=(a03*a06);
  a21=arg[2]? arg[2][28] : 0;
  a52=arg[1]? arg[1][1] : 0;
  a45=arg[2]? arg[2][16] : 0;
  a40=(a45*a16);
  a49=(a28*a17);
  a40=(a40-a49);
  a27=(a02*a40);
  a27=(a35+a27);
  a27=(a27+a37);
  a27=(a27+a38);
  a01=(a27*a16);
  a14=(a25-a26);
  a45=(a45*a17);
  a58=(a45+a50);
  a02=(a02*a58);
  a14=(a14+a02);
  a45=(a24+a45);
  a45=(a45+a50);
  a45=(a45+a34);
  a45=(a45+a23);
  a45=(a12*a45);
  a14=(a14-a45);
  a14=(a14+a30);
  a14=(a14+a31);
  a45=(a14*a17);
  a01=(a01+a45);
  a14=(a14*a16);
  a27=(a27*a17);
  a14=(a14-a27);
  a27=(a01/a14);
  a27=atan(a27);
  a52=(a52+a27);
  a27=(a21*a52);
  a45=casadi_sq(a01);
  a02=casadi_sq(a14);
  a02=(a45+a02);
  a27=(a27*a02);
  a59=casadi_sq(a14);
  a45=(a45/a59);
  a45=(a36+a45);
  a45=sqrt(a45);
  a59=(1./a45);
  a60=(a59/a14);
  a60=(a60*a01);
  a60=(a60*a16);
  a61=(a17/a45);
  a60=(a60-a61);
  a27=(a27*a60);
  a60=arg[2]? arg[2][27] : 0;
  a61=arg[2]? arg[2][26] : 0;
  a62=casadi_sq(a52);
  a61=(a61*a62);
  a60=(a60+a61);
  a61=(a60*a02);
  a62=(a16/a45);
  a63=(a59/a14);
  a63=(a63*a01);
  a63=(a63*a17);
  a62=(a62+a63);
  a61=(a61*a62);
  a27=(a27-a61);
  a15=(a15*a27);
  a15=(a15*a07);
  a19=(a19+a15);
  a15=(a09*a06);
  a43=(a43*a39);
  a29=(a17/a29);
  a42=(a42/a05);
  a42=(a42*a46);
  a42=(a42*a16);
  a29=(a29-a42);
  a43=(a43*a29);
  a22=(a22*a39);
  a22=(a22*a55);
  a22=(a22*a41);
  a43=(a43-a22);
  a15=(a15*a43);
  a15=(a15*a08);
  a19=(a19+a15);
  a15=(a09*a06);
  a60=(a60*a02);
  a45=(a17/a45);
  a59=(a59/a14);
  a59=(a59*a01);
  a59=(a59*a16);
  a45=(a45-a59);
  a60=(a60*a45);
  a21=(a21*a52);
  a21=(a21*a02);
  a21=(a21*a62);
  a60=(a60-a21);
  a15=(a15*a60);
  a15=(a15*a08);
  a19=(a19+a15);
  a15=(a56*a10);
  a21=arg[2]? arg[2][18] : 0;
  a62=arg[2]? arg[2][17] : 0;
  a02=(a35+a37);
  a52=(a02*a07);
  a45=(a25-a26);
  a59=(a24+a34);
  a59=(a12*a59);
  a45=(a45-a59);
  a45=(a45+a30);
  a59=(a45*a08);
  a52=(a52+a59);
  a45=(a45*a07);
  a02=(a02*a08);
  a45=(a45-a02);
  a02=(a52/a45);
  a02=atan(a02);
  a02=casadi_sq(a02);
  a02=(a62*a02);
  a02=(a21+a02);
  a15=(a15*a02);
  a59=casadi_sq(a52);
  a01=casadi_sq(a45);
  a01=(a59+a01);
  a15=(a15*a01);
  a14=casadi_sq(a45);
  a59=(a59/a14);
  a59=(a36+a59);
  a59=sqrt(a59);
  a14=(a08/a59);
  a22=(1./a59);
  a41=(a22/a45);
  a41=(a41*a52);
  a41=(a41*a07);
  a14=(a14-a41);
  a15=(a15*a14);
  a15=(a15*a08);
  a19=(a19+a15);
  a15=(a56*a10);
  a35=(a35+a37);
  a35=(a35+a38);
  a38=(a35*a33);
  a25=(a25-a26);
  a24=(a24+a34);
  a24=(a24+a23);
  a12=(a12*a24);
  a25=(a25-a12);
  a25=(a25+a30);
  a25=(a25+a31);
  a31=(a25*a32);
  a38=(a38+a31);
  a25=(a25*a33);
  a35=(a35*a32);
  a25=(a25-a35);
  a35=(a38/a25);
  a35=atan(a35);
  a35=casadi_sq(a35);
  a62=(a62*a35);
  a21=(a21+a62);
  a15=(a15*a21);
  a62=casadi_sq(a38);
  a35=casadi_sq(a25);
  a35=(a62+a35);
  a15=(a15*a35);
  a31=casadi_sq(a25);
  a62=(a62/a31);
  a36=(a36+a62);
  a36=sqrt(a36);
  a62=(a32/a36);
  a31=(1./a36);
  a30=(a31/a25);
  a30=(a30*a38);
  a30=(a30*a33);
  a62=(a62-a30);
  a15=(a15*a62);
  a15=(a15*a08);
  a19=(a19+a15);
  a15=(a13*a10);
  a15=(a15*a02);
  a15=(a15*a01);
  a59=(a07/a59);
  a22=(a22/a45);
  a22=(a22*a52);
  a22=(a22*a08);
  a59=(a59+a22);
  a15=(a15*a59);
  a15=(a15*a07);
  a19=(a19-a15);
  a15=(a13*a10);
  a15=(a15*a21);
  a15=(a15*a35);
  a36=(a33/a36);
  a31=(a31/a25);
  a31=(a31*a38);
  a31=(a31*a32);
  a36=(a36+a31);
  a15=(a15*a36);
  a15=(a15*a07);
  a19=(a19-a15);
  a15=arg[2]? arg[2][29] : 0;
  a31=(a03*a15);
  a31=(a31*a06);
  a31=(a31*a39);
  a31=(a31*a51);
  a31=(a31*a20);
  a31=(a31*a07);
  a19=(a19+a31);
  a31=(a09*a15);
  a31=(a31*a06);
  a31=(a31*a39);
  a31=(a31*a55);
  a31=(a31*a20);
  a31=(a31*a08);
  a19=(a19-a31);
  a18=(a19/a18);
  a31=(a03*a06);
  a31=(a31*a44);
  a31=(a31*a33);
  a08=(a03*a06);
  a08=(a08*a27);
  a08=(a08*a33);
  a31=(a31+a08);
  a08=(a09*a06);
  a08=(a08*a43);
  a08=(a08*a32);
  a31=(a31+a08);
  a08=(a09*a06);
  a08=(a08*a60);
  a08=(a08*a32);
  a31=(a31+a08);
  a56=(a56*a10);
  a56=(a56*a21);
  a56=(a56*a35);
  a56=(a56*a62);
  a56=(a56*a32);
  a31=(a31+a56);
  a13=(a13*a10);
  a13=(a13*a21);
  a13=(a13*a35);
  a13=(a13*a36);
  a13=(a13*a33);
  a31=(a31-a13);
  a03=(a03*a15);
  a03=(a03*a06);
  a03=(a03*a39);
  a03=(a03*a51);
  a03=(a03*a20);
  a03=(a03*a33);
  a31=(a31+a03);
  a09=(a09*a15);
  a09=(a09*a06);
  a09=(a09*a39);
  a09=(a09*a55);
  a09=(a09*a20);
  a09=(a09*a32);
  a31=(a31-a09);
  a09=(a53*a19);
  a31=(a31-a09);
  a57=(a31/a57);
  a40=(a40*a60);
  a58=(a58*a27);
  a40=(a40+a58);
  a44=(a28*a44);
  a44=(a44*a16);
  a40=(a40+a44);
  a28=(a28*a43);
  a28=(a28*a17);
  a40=(a40-a28);
  a28=(a15*a39);
  a43=arg[2]? arg[2][30] : 0;
  a17=(a43*a17);
  a50=(a50-a17);
  a28=(a28*a50);
  a28=(a28*a51);
  a28=(a28*a20);
  a40=(a40+a28);
  a15=(a15*a39);
  a43=(a43*a16);
  a43=(a43+a49);
  a15=(a15*a43);
  a15=(a15*a55);
  a15=(a15*a20);
  a40=(a40+a15);
  a19=(a11*a19);
  a40=(a40-a19);
  a31=(a00*a31);
  a40=(a40-a31);
  a40=(a40/a54);
  a00=(a00*a40);
  a57=(a57-a00);
  a53=(a53*a57);
  a18=(a18-a53);
  a11=(a11*a40);
  a18=(a18-a11);
  a48=(a48+a18);
  if (res[0]!=0) res[0][3]=a48;
  a47=(a47+a57);
  if (res[0]!=0) res[0][4]=a47;
  a04=(a04+a40);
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

/* tuv_n2_eom:(x[6],u[2],p[40])->(E[3x3],F[3],tau_bg[3],tau_h[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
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
  a30=arg[2]? arg[2][35] : 0;
  a31=(a29-a30);
  a32=(a28*a07);
  a32=(a32*a06);
  a31=(a31+a32);
  a33=(a00*a01);
  a33=(a33*a26);
  a33=(a33*a04);
  a31=(a31+a33);
  a34=(a00*a01);
  a35=arg[0]? arg[0][4] : 0;
  a34=(a34*a35);
  a34=(a34*a19);
  a31=(a31+a34);
  a36=(a31*a06);
  a37=arg[2]? arg[2][38] : 0;
  a38=(a28*a07);
  a38=(a38*a05);
  a38=(a37-a38);
  a39=(a11*a01);
  a39=(a39*a26);
  a39=(a39*a03);
  a38=(a38+a39);
  a40=(a11*a01);
  a40=(a40*a35);
  a40=(a40*a18);
  a38=(a38+a40);
  a41=(a38*a05);
  a42=(a36-a41);
  a42=(a08*a42);
  a23=(a23+a42);
  a27=(a27*a23);
  a42=(a11*a01);
  a42=(a42*a04);
  a42=(a42*a06);
  a43=(a11*a01);
  a43=(a43*a03);
  a43=(a43*a05);
  a42=(a42+a43);
  a42=(a26*a42);
  a43=(a07*a02);
  a42=(a42+a43);
  a43=(a07*a20);
  a44=(a38*a06);
  a45=(a31*a05);
  a45=(a44+a45);
  a45=(a13*a45);
  a43=(a43+a45);
  a42=(a42*a43);
  a27=(a27+a42);
  a42=(a00*a01);
  a42=(a42*a26);
  a42=(a42*a04);
  a42=(a42*a05);
  a45=(a11*a01);
  a45=(a45*a26);
  a45=(a45*a06);
  a45=(a45*a03);
  a42=(a42+a45);
  a45=(a23*a42);
  a27=(a27-a45);
  a45=(a11*a01);
  a45=(a45*a26);
  a45=(a45*a04);
  a45=(a45*a06);
  a46=(a11*a01);
  a46=(a46*a26);
  a46=(a46*a03);
  a46=(a46*a05);
  a45=(a45+a46);
  a46=(a43*a45);
  a27=(a27-a46);
  a02=(a08*a02);
  a46=arg[2]? arg[2][34] : 0;
  a47=(a46*a06);
  a42=(a26*a42);
  a47=(a47+a42);
  a42=(a00*a01);
  a42=(a42*a35);
  a42=(a42*a19);
  a42=(a42*a05);
  a48=(a11*a01);
  a48=(a48*a35);
  a48=(a48*a06);
  a48=(a48*a18);
  a42=(a42+a48);
  a48=(a35*a42);
  a47=(a47+a48);
  a38=(a38*a06);
  a31=(a31*a05);
  a38=(a38+a31);
  a31=(a07*a38);
  a47=(a47-a31);
  a31=arg[2]? arg[2][39] : 0;
  a48=(a31*a05);
  a47=(a47-a48);
  a02=(a02*a47);
  a27=(a27+a02);
  a10=(a13*a10);
  a02=(a46*a05);
  a45=(a26*a45);
  a02=(a02+a45);
  a45=(a11*a01);
  a45=(a45*a35);
  a45=(a45*a19);
  a45=(a45*a06);
  a48=(a11*a01);
  a48=(a48*a35);
  a48=(a48*a18);
  a48=(a48*a05);
  a45=(a45+a48);
  a48=(a35*a45);
  a02=(a02+a48);
  a36=(a36-a41);
  a48=(a28*a07);
  a49=casadi_sq(a06);
  a48=(a48*a49);
  a36=(a36-a48);
  a48=(a28*a07);
  a49=casadi_sq(a05);
  a48=(a48*a49);
  a36=(a36-a48);
  a48=(a07*a36);
  a02=(a02+a48);
  a48=(a31*a06);
  a02=(a02+a48);
  a10=(a10*a02);
  a27=(a27+a10);
  a10=(a00*a01);
  a10=(a10*a12);
  a48=(a00*a01);
  a49=(a11*a01);
  a26=casadi_sq(a26);
  a49=(a49*a26);
  a49=(a49*a03);
  a50=(a46+a49);
  a48=(a48*a50);
  a48=(a48*a04);
  a50=(a11*a01);
  a51=(a11*a01);
  a51=(a51*a26);
  a51=(a51*a04);
  a26=(a31+a51);
  a50=(a50*a26);
  a50=(a50*a03);
  a48=(a48+a50);
  a10=(a10*a48);
  a27=(a27+a10);
  a10=(a00*a01);
  a10=(a10*a12);
  a48=(a00*a01);
  a46=(a46+a49);
  a49=(a11*a01);
  a50=casadi_sq(a35);
  a49=(a49*a50);
  a49=(a49*a18);
  a46=(a46+a49);
  a48=(a48*a46);
  a48=(a48*a04);
  a49=(a11*a01);
  a31=(a31+a51);
  a51=(a11*a01);
  a51=(a51*a50);
  a51=(a51*a19);
  a31=(a31+a51);
  a49=(a49*a31);
  a49=(a49*a03);
  a48=(a48+a49);
  a10=(a10*a48);
  a27=(a27+a10);
  if (res[1]!=0) res[1][0]=a27;
  a27=(a35*a21);
  a10=(a00*a01);
  a10=(a10*a06);
  a10=(a10*a18);
  a48=(a11*a01);
  a48=(a48*a19);
  a48=(a48*a05);
  a10=(a10+a48);
  a10=(a07*a10);
  a27=(a27+a10);
  a27=(a27*a23);
  a10=(a11*a01);
  a10=(a10*a19);
  a10=(a10*a06);
  a48=(a11*a01);
  a48=(a48*a18);
  a48=(a48*a05);
  a10=(a10+a48);
  a35=(a35*a10);
  a10=(a07*a15);
  a35=(a35+a10);
  a35=(a35*a43);
  a27=(a27+a35);
  a42=(a23*a42);
  a27=(a27-a42);
  a45=(a43*a45);
  a27=(a27-a45);
  a15=(a08*a15);
  a15=(a15*a47);
  a27=(a27+a15);
  a13=(a13*a21);
  a13=(a13*a02);
  a27=(a27+a13);
  a13=(a00*a01);
  a13=(a13*a12);
  a12=(a00*a01);
  a12=(a12*a46);
  a12=(a12*a19);
  a46=(a11*a01);
  a46=(a46*a31);
  a46=(a46*a18);
  a12=(a12+a46);
  a13=(a13*a12);
  a27=(a27+a13);
  if (res[1]!=0) res[1][1]=a27;
  a24=(a24*a47);
  a20=(a20*a02);
  a24=(a24+a20);
  a23=(a23*a38);
  a24=(a24+a23);
  a43=(a43*a36);
  a24=(a24-a43);
  a08=(a08*a28);
  a08=(a08*a47);
  a24=(a24+a08);
  if (res[1]!=0) res[1][2]=a24;
  a24=arg[2]? arg[2][9] : 0;
  a08=(a00*a24);
  a08=(a08*a01);
  a08=(a08*a03);
  a47=(a11*a17);
  a43=arg[2]? arg[2][31] : 0;
  a14=(a43*a14);
  a36=arg[2]? arg[2][3] : 0;
  a14=(a14-a36);
  a47=(a47*a14);
  a47=(a47*a03);
  a08=(a08+a47);
  a47=(a11*a01);
  a47=(a47*a43);
  a47=(a47*a09);
  a47=(a47*a03);
  a08=(a08+a47);
  if (res[2]!=0) res[2][0]=a08;
  a08=(a00*a24);
  a08=(a08*a01);
  a08=(a08*a18);
  a47=-2.5000000000000000e-01;
  a36=(a47*a17);
  a36=(a36*a14);
  a36=(a36*a18);
  a08=(a08+a36);
  a36=(a11*a01);
  a36=(a36*a43);
  a36=(a36*a09);
  a36=(a36*a18);
  a08=(a08+a36);
  if (res[2]!=0) res[2][1]=a08;
  a08=(a28*a05);
  a36=arg[2]? arg[2][8] : 0;
  a36=(a36*a06);
  a36=(a08+a36);
  a24=(a24*a36);
  a43=(a43*a09);
  a22=(a22*a06);
  a08=(a08+a22);
  a25=(a25*a05);
  a08=(a08+a25);
  a43=(a43*a08);
  a24=(a24-a43);
  if (res[2]!=0) res[2][2]=a24;
  a24=(a00*a01);
  a43=arg[2]? arg[2][24] : 0;
  a08=(a29-a30);
  a25=arg[2]? arg[2][36] : 0;
  a22=arg[2]? arg[2][37] : 0;
  a09=(a28*a06);
  a36=(a22+a09);
  a14=(a00*a01);
  a14=(a14*a04);
  a36=(a36+a14);
  a23=(a00*a01);
  a23=(a23*a19);
  a36=(a36+a23);
  a36=(a25*a36);
  a08=(a08-a36);
  a08=(a08+a32);
  a08=(a08+a33);
  a08=(a08+a34);
  a32=(a08*a05);
  a44=(a44+a32);
  a32=casadi_sq(a44);
  a08=(a08*a06);
  a08=(a08-a41);
  a41=casadi_sq(a08);
  a41=(a32+a41);
  a36=(a43*a41);
  a38=1.;
  a20=casadi_sq(a08);
  a32=(a32/a20);
  a32=(a38+a32);
  a32=sqrt(a32);
  a20=(1./a32);
  a02=(a20/a08);
  a02=(a02*a44);
  a02=(a02*a06);
  a27=(a05/a32);
  a02=(a02-a27);
  a36=(a36*a02);
  a27=arg[2]? arg[2][25] : 0;
  a13=arg[1]? arg[1][0] : 0;
  a27=(a27+a13);
  a13=(a44/a08);
  a13=atan(a13);
  a27=(a27+a13);
  a36=(a36*a27);
  a12=arg[2]? arg[2][23] : 0;
  a46=arg[2]? arg[2][22] : 0;
  a31=casadi_sq(a27);
  a46=(a46*a31);
  a12=(a12+a46);
  a46=(a12*a41);
  a31=(a06/a32);
  a21=(a20/a08);
  a21=(a21*a44);
  a21=(a21*a05);
  a31=(a31+a21);
  a46=(a46*a31);
  a36=(a36-a46);
  a24=(a24*a36);
  a24=(a24*a04);
  a46=(a00*a01);
  a21=arg[2]? arg[2][28] : 0;
  a15=arg[1]? arg[1][1] : 0;
  a45=arg[2]? arg[2][16] : 0;
  a42=(a45*a06);
  a35=(a28*a05);
  a42=(a42-a35);
  a10=(a07*a42);
  a10=(a37+a10);
  a10=(a10+a39);
  a10=(a10+a40);
  a48=(a10*a06);
  a49=(a29-a30);
  a45=(a45*a05);
  a51=(a45+a09);
  a07=(a07*a51);
  a49=(a49+a07);
  a45=(a22+a45);
  a45=(a45+a09);
  a45=(a45+a14);
  a45=(a45+a23);
  a45=(a25*a45);
  a49=(a49-a45);
  a49=(a49+a33);
  a49=(a49+a34);
  a45=(a49*a05);
  a48=(a48+a45);
  a49=(a49*a06);
  a10=(a10*a05);
  a49=(a49-a10);
  a10=(a48/a49);
  a10=atan(a10);
  a15=(a15+a10);
  a10=(a21*a15);
  a45=casadi_sq(a48);
  a07=casadi_sq(a49);
  a07=(a45+a07);
  a10=(a10*a07);
  a50=casadi_sq(a49);
  a45=(a45/a50);
  a45=(a38+a45);
  a45=sqrt(a45);
  a50=(1./a45);
  a26=(a50/a49);
  a26=(a26*a48);
  a26=(a26*a06);
  a52=(a05/a45);
  a26=(a26-a52);
  a10=(a10*a26);
  a26=arg[2]? arg[2][27] : 0;
  a52=arg[2]? arg[2][26] : 0;
  a53=casadi_sq(a15);
  a52=(a52*a53);
  a26=(a26+a52);
  a52=(a26*a07);
  a53=(a06/a45);
  a54=(a50/a49);
  a54=(a54*a48);
  a54=(a54*a05);
  a53=(a53+a54);
  a52=(a52*a53);
  a10=(a10-a52);
  a46=(a46*a10);
  a46=(a46*a04);
  a24=(a24+a46);
  a46=(a11*a01);
  a12=(a12*a41);
  a32=(a05/a32);
  a20=(a20/a08);
  a20=(a20*a44);
  a20=(a20*a06);
  a32=(a32-a20);
  a12=(a12*a32);
  a43=(a43*a41);
  a43=(a43*a31);
  a43=(a43*a27);
  a12=(a12-a43);
  a46=(a46*a12);
  a46=(a46*a03);
  a24=(a24+a46);
  a46=(a11*a01);
  a26=(a26*a07);
  a45=(a05/a45);
  a50=(a50/a49);
  a50=(a50*a48);
  a50=(a50*a06);
  a45=(a45-a50);
  a26=(a26*a45);
  a21=(a21*a15);
  a21=(a21*a07);
  a21=(a21*a53);
  a26=(a26-a21);
  a46=(a46*a26);
  a46=(a46*a03);
  a24=(a24+a46);
  a46=(a47*a17);
  a21=arg[2]? arg[2][18] : 0;
  a53=arg[2]? arg[2][17] : 0;
  a07=(a37+a39);
  a15=(a07*a04);
  a45=(a29-a30);
  a50=(a22+a14);
  a50=(a25*a50);
  a45=(a45-a50);
  a45=(a45+a33);
  a50=(a45*a03);
  a15=(a15+a50);
  a45=(a45*a04);
  a07=(a07*a03);
  a45=(a45-a07);
  a07=(a15/a45);
  a07=atan(a07);
  a07=casadi_sq(a07);
  a07=(a53*a07);
  a07=(a21+a07);
  a46=(a46*a07);
  a50=casadi_sq(a15);
  a48=casadi_sq(a45);
  a48=(a50+a48);
  a46=(a46*a48);
  a49=casadi_sq(a45);
  a50=(a50/a49);
  a50=(a38+a50);
  a50=sqrt(a50);
  a49=(a03/a50);
  a43=(1./a50);
  a27=(a43/a45);
  a27=(a27*a15);
  a27=(a27*a04);
  a49=(a49-a27);
  a46=(a46*a49);
  a46=(a46*a03);
  a24=(a24+a46);
  a46=(a47*a17);
  a37=(a37+a39);
  a37=(a37+a40);
  a40=(a37*a19);
  a29=(a29-a30);
  a22=(a22+a14);
  a22=(a22+a23);
  a25=(a25*a22);
  a29=(a29-a25);
  a29=(a29+a33);
  a29=(a29+a34);
  a34=(a29*a18);
  a40=(a40+a34);
  a29=(a29*a19);
  a37=(a37*a18);
  a29=(a29-a37);
  a37=(a40/a29);
  a37=atan(a37);
  a37=casadi_sq(a37);
  a53=(a53*a37);
  a21=(a21+a53);
  a46=(a46*a21);
  a53=casadi_sq(a40);
  a37=casadi_sq(a29);
  a37=(a53+a37);
  a46=(a46*a37);
  a34=casadi_sq(a29);
  a53=(a53/a34);
  a38=(a38+a53);
  a38=sqrt(a38);
  a53=(a18/a38);
  a34=(1./a38);
  a33=(a34/a29);
  a33=(a33*a40);
  a33=(a33*a19);
  a53=(a53-a33);
  a46=(a46*a53);
  a46=(a46*a03);
  a24=(a24+a46);
  a46=(a16*a17);
  a46=(a46*a07);
  a46=(a46*a48);
  a50=(a04/a50);
  a43=(a43/a45);
  a43=(a43*a15);
  a43=(a43*a03);
  a50=(a50+a43);
  a46=(a46*a50);
  a46=(a46*a04);
  a24=(a24-a46);
  a46=(a16*a17);
  a46=(a46*a21);
  a46=(a46*a37);
  a38=(a19/a38);
  a34=(a34/a29);
  a34=(a34*a40);
  a34=(a34*a18);
  a38=(a38+a34);
  a46=(a46*a38);
  a46=(a46*a04);
  a24=(a24-a46);
  a46=arg[2]? arg[2][29] : 0;
  a34=(a00*a46);
  a34=(a34*a01);
  a34=(a34*a41);
  a34=(a34*a02);
  a34=(a34*a13);
  a34=(a34*a04);
  a24=(a24+a34);
  a34=(a11*a46);
  a34=(a34*a01);
  a34=(a34*a41);
  a34=(a34*a31);
  a34=(a34*a13);
  a34=(a34*a03);
  a24=(a24-a34);
  if (res[3]!=0) res[3][0]=a24;
  a24=(a00*a01);
  a24=(a24*a36);
  a24=(a24*a19);
  a34=(a00*a01);
  a34=(a34*a10);
  a34=(a34*a19);
  a24=(a24+a34);
  a34=(a11*a01);
  a34=(a34*a12);
  a34=(a34*a18);
  a24=(a24+a34);
  a34=(a11*a01);
  a34=(a34*a26);
  a34=(a34*a18);
  a24=(a24+a34);
  a47=(a47*a17);
  a47=(a47*a21);
  a47=(a47*a37);
  a47=(a47*a53);
  a47=(a47*a18);
  a24=(a24+a47);
  a16=(a16*a17);
  a16=(a16*a21);
  a16=(a16*a37);
  a16=(a16*a38);
  a16=(a16*a19);
  a24=(a24-a16);
  a00=(a00*a46);
  a00=(a00*a01);
  a00=(a00*a41);
  a00=(a00*a02);
  a00=(a00*a13);
  a00=(a00*a19);
  a24=(a24+a00);
  a11=(a11*a46);
  a11=(a11*a01);
  a11=(a11*a41);
  a11=(a11*a31);
  a11=(a11*a13);
  a11=(a11*a18);
  a24=(a24-a11);
  if (res[3]!=0) res[3][1]=a24;
  a42=(a42*a26);
  a51=(a51*a10);
  a42=(a42+a51);
  a36=(a28*a36);
  a36=(a36*a06);
  a42=(a42+a36);
  a28=(a28*a12);
  a28=(a28*a05);
  a42=(a42-a28);
  a28=(a46*a41);
  a12=arg[2]? arg[2][30] : 0;
  a05=(a12*a05);
  a09=(a09-a05);
  a28=(a28*a09);
  a28=(a28*a02);
  a28=(a28*a13);
  a42=(a42+a28);
  a46=(a46*a41);
  a12=(a12*a06);
  a12=(a12+a35);
  a46=(a46*a12);
  a46=(a46*a31);
  a46=(a46*a13);
  a42=(a42+a46);
  if (res[3]!=0) res[3][2]=a42;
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

/* tuv_n2_output:(x[6],p[40])->(y[2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[1]? arg[1][37] : 0;
  a1=arg[1]? arg[1][15] : 0;
  a2=arg[0]? arg[0][2] : 0;
  a3=cos(a2);
  a1=(a1*a3);
  a0=(a0+a1);
  a1=5.0000000000000000e-01;
  a3=arg[1]? arg[1][0] : 0;
  a4=(a1*a3);
  a5=arg[0]? arg[0][0] : 0;
  a5=cos(a5);
  a4=(a4*a5);
  a0=(a0+a4);
  a1=(a1*a3);
  a3=arg[0]? arg[0][1] : 0;
  a3=cos(a3);
  a1=(a1*a3);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a2;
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

/* tuv_n2_lie:(x[6],u[2],p[40])->(H[2],G[2],phi[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64;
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
  a31=arg[2]? arg[2][35] : 0;
  a32=(a30-a31);
  a33=(a06*a10);
  a33=(a33*a13);
  a32=(a32+a33);
  a34=(a14*a01);
  a34=(a34*a03);
  a34=(a34*a05);
  a32=(a32+a34);
  a35=(a14*a01);
  a35=(a35*a07);
  a35=(a35*a09);
  a32=(a32+a35);
  a36=(a32*a13);
  a37=arg[2]? arg[2][38] : 0;
  a38=(a06*a10);
  a38=(a38*a12);
  a38=(a37-a38);
  a39=(a00*a01);
  a39=(a39*a03);
  a39=(a39*a04);
  a38=(a38+a39);
  a40=(a00*a01);
  a40=(a40*a07);
  a08=sin(a08);
  a40=(a40*a08);
  a38=(a38+a40);
  a41=(a38*a12);
  a42=(a36-a41);
  a42=(a29*a42);
  a28=(a28+a42);
  a23=(a23*a28);
  a42=(a00*a01);
  a42=(a42*a05);
  a42=(a42*a13);
  a43=(a00*a01);
  a43=(a43*a04);
  a43=(a43*a12);
  a42=(a42+a43);
  a42=(a03*a42);
  a43=(a14*a01);
  a43=(a43*a05);
  a43=(a43*a13);
  a44=(a14*a01);
  a44=(a44*a04);
  a44=(a44*a12);
  a43=(a43+a44);
  a44=(a10*a43);
  a42=(a42+a44);
  a44=arg[2]? arg[2][13] : 0;
  a45=arg[2]? arg[2][6] : 0;
  a46=(a22*a45);
  a44=(a44-a46);
  a46=(a10*a44);
  a47=arg[2]? arg[2][12] : 0;
  a47=(a47+a22);
  a48=(a38*a13);
  a49=(a32*a12);
  a49=(a48+a49);
  a49=(a47*a49);
  a46=(a46+a49);
  a42=(a42*a46);
  a23=(a23+a42);
  a42=(a14*a01);
  a42=(a42*a03);
  a42=(a42*a05);
  a42=(a42*a12);
  a49=(a00*a01);
  a49=(a49*a03);
  a49=(a49*a13);
  a49=(a49*a04);
  a42=(a42+a49);
  a49=(a28*a42);
  a23=(a23-a49);
  a49=(a00*a01);
  a49=(a49*a03);
  a49=(a49*a05);
  a49=(a49*a13);
  a50=(a00*a01);
  a50=(a50*a03);
  a50=(a50*a04);
  a50=(a50*a12);
  a49=(a49+a50);
  a50=(a46*a49);
  a23=(a23-a50);
  a50=(a29*a43);
  a51=arg[2]? arg[2][34] : 0;
  a52=(a51*a13);
  a42=(a03*a42);
  a52=(a52+a42);
  a42=(a14*a01);
  a42=(a42*a07);
  a42=(a42*a09);
  a42=(a42*a12);
  a53=(a00*a01);
  a53=(a53*a07);
  a53=(a53*a13);
  a53=(a53*a08);
  a42=(a42+a53);
  a53=(a07*a42);
  a52=(a52+a53);
  a38=(a38*a13);
  a32=(a32*a12);
  a38=(a38+a32);
  a32=(a10*a38);
  a52=(a52-a32);
  a32=arg[2]? arg[2][39] : 0;
  a53=(a32*a12);
  a52=(a52-a53);
  a50=(a50*a52);
  a23=(a23+a50);
  a50=(a47*a18);
  a53=(a51*a12);
  a49=(a03*a49);
  a53=(a53+a49);
  a49=(a00*a01);
  a49=(a49*a07);
  a49=(a49*a09);
  a49=(a49*a13);
  a54=(a00*a01);
  a54=(a54*a07);
  a54=(a54*a08);
  a54=(a54*a12);
  a49=(a49+a54);
  a54=(a07*a49);
  a53=(a53+a54);
  a36=(a36-a41);
  a54=(a06*a10);
  a55=casadi_sq(a13);
  a54=(a54*a55);
  a36=(a36-a54);
  a54=(a06*a10);
  a55=casadi_sq(a12);
  a54=(a54*a55);
  a36=(a36-a54);
  a54=(a10*a36);
  a53=(a53+a54);
  a54=(a32*a13);
  a53=(a53+a54);
  a50=(a50*a53);
  a23=(a23+a50);
  a50=(a14*a01);
  a54=arg[2]? arg[2][2] : 0;
  a54=(a54+a20);
  a50=(a50*a54);
  a20=(a14*a01);
  a55=(a00*a01);
  a03=casadi_sq(a03);
  a55=(a55*a03);
  a55=(a55*a04);
  a56=(a51+a55);
  a20=(a20*a56);
  a20=(a20*a05);
  a56=(a00*a01);
  a57=(a00*a01);
  a57=(a57*a03);
  a57=(a57*a05);
  a03=(a32+a57);
  a56=(a56*a03);
  a56=(a56*a04);
  a20=(a20+a56);
  a50=(a50*a20);
  a23=(a23+a50);
  a50=(a14*a01);
  a50=(a50*a54);
  a20=(a14*a01);
  a51=(a51+a55);
  a55=(a00*a01);
  a56=casadi_sq(a07);
  a55=(a55*a56);
  a55=(a55*a08);
  a51=(a51+a55);
  a20=(a20*a51);
  a20=(a20*a05);
  a55=(a00*a01);
  a57=(a32+a57);
  a03=(a00*a01);
  a03=(a03*a56);
  a03=(a03*a09);
  a57=(a57+a03);
  a55=(a55*a57);
  a55=(a55*a04);
  a20=(a20+a55);
  a50=(a50*a20);
  a23=(a23+a50);
  a16=(a16-a23);
  a23=casadi_sq(a43);
  a23=(a23*a29);
  a50=casadi_sq(a18);
  a50=(a50*a47);
  a23=(a23+a50);
  a50=(a01*a54);
  a20=2.5000000000000000e-01;
  a55=(a20*a17);
  a50=(a50*a55);
  a23=(a23+a50);
  a50=(a16/a23);
  a55=(a29*a43);
  a03=(a14*a01);
  a03=(a03*a09);
  a03=(a03*a13);
  a56=(a14*a01);
  a56=(a56*a08);
  a56=(a56*a12);
  a03=(a03+a56);
  a55=(a55*a03);
  a56=(a47*a18);
  a58=(a14*a01);
  a58=(a58*a09);
  a58=(a58*a12);
  a59=(a00*a01);
  a59=(a59*a13);
  a59=(a59*a08);
  a58=(a58+a59);
  a56=(a56*a58);
  a55=(a55+a56);
  a56=(a14*a01);
  a56=(a56*a54);
  a59=(a20*a17);
  a59=(a59*a05);
  a59=(a59*a09);
  a60=(a20*a17);
  a60=(a60*a04);
  a60=(a60*a08);
  a59=(a59+a60);
  a56=(a56*a59);
  a55=(a55+a56);
  a55=(a55/a23);
  a56=(a14*a15);
  a56=(a56*a01);
  a56=(a56*a08);
  a59=-2.5000000000000000e-01;
  a60=(a59*a17);
  a60=(a60*a21);
  a60=(a60*a08);
  a56=(a56+a60);
  a60=(a00*a01);
  a60=(a60*a19);
  a60=(a60*a22);
  a60=(a60*a08);
  a56=(a56+a60);
  a60=(a07*a58);
  a21=(a14*a01);
  a21=(a21*a13);
  a21=(a21*a08);
  a61=(a00*a01);
  a61=(a61*a09);
  a61=(a61*a12);
  a21=(a21+a61);
  a21=(a10*a21);
  a60=(a60+a21);
  a60=(a60*a28);
  a21=(a00*a01);
  a21=(a21*a09);
  a21=(a21*a13);
  a61=(a00*a01);
  a61=(a61*a08);
  a61=(a61*a12);
  a21=(a21+a61);
  a07=(a07*a21);
  a21=(a10*a03);
  a07=(a07+a21);
  a07=(a07*a46);
  a60=(a60+a07);
  a42=(a28*a42);
  a60=(a60-a42);
  a49=(a46*a49);
  a60=(a60-a49);
  a49=(a29*a03);
  a49=(a49*a52);
  a60=(a60+a49);
  a49=(a47*a58);
  a49=(a49*a53);
  a60=(a60+a49);
  a49=(a14*a01);
  a49=(a49*a54);
  a42=(a14*a01);
  a42=(a42*a51);
  a42=(a42*a09);
  a51=(a00*a01);
  a51=(a51*a57);
  a51=(a51*a08);
  a42=(a42+a51);
  a49=(a49*a42);
  a60=(a60+a49);
  a56=(a56-a60);
  a60=(a55*a16);
  a56=(a56-a60);
  a60=casadi_sq(a03);
  a60=(a60*a29);
  a49=casadi_sq(a58);
  a49=(a49*a47);
  a60=(a60+a49);
  a49=(a14*a01);
  a49=(a49*a54);
  a54=(a20*a17);
  a49=(a49*a54);
  a60=(a60+a49);
  a49=casadi_sq(a55);
  a49=(a49*a23);
  a60=(a60-a49);
  a49=(a56/a60);
  a58=(a44*a58);
  a24=(a24+a26);
  a26=(a29*a06);
  a24=(a24+a26);
  a03=(a03*a24);
  a58=(a58+a03);
  a18=(a44*a18);
  a43=(a43*a24);
  a18=(a18+a43);
  a18=(a18/a23);
  a43=(a18*a55);
  a43=(a43*a23);
  a58=(a58-a43);
  a58=(a58/a60);
  a43=(a06*a12);
  a03=arg[2]? arg[2][8] : 0;
  a03=(a03*a13);
  a03=(a43+a03);
  a15=(a15*a03);
  a19=(a19*a22);
  a45=(a45*a13);
  a43=(a43+a45);
  a25=(a25*a12);
  a43=(a43+a25);
  a19=(a19*a43);
  a15=(a15-a19);
  a19=(a27*a52);
  a44=(a44*a53);
  a19=(a19+a44);
  a28=(a28*a38);
  a19=(a19+a28);
  a46=(a46*a36);
  a19=(a19-a46);
  a29=(a29*a06);
  a29=(a29*a52);
  a19=(a19+a29);
  a15=(a15-a19);
  a16=(a18*a16);
  a15=(a15-a16);
  a56=(a58*a56);
  a15=(a15-a56);
  a56=arg[2]? arg[2][5] : 0;
  a16=arg[2]? arg[2][14] : 0;
  a56=(a56+a16);
  a27=(a27*a06);
  a56=(a56+a27);
  a24=(a06*a24);
  a56=(a56+a24);
  a24=casadi_sq(a18);
  a24=(a24*a23);
  a56=(a56-a24);
  a24=casadi_sq(a58);
  a24=(a24*a60);
  a56=(a56-a24);
  a15=(a15/a56);
  a24=(a58*a15);
  a49=(a49-a24);
  a24=(a55*a49);
  a50=(a50-a24);
  a24=(a18*a15);
  a50=(a50-a24);
  a50=(a11*a50);
  a24=(a00*a01);
  a24=(a24*a08);
  a49=(a24*a49);
  a50=(a50+a49);
  a49=(a06*a12);
  a27=(a49*a15);
  a50=(a50-a27);
  a02=(a02+a50);
  a02=(a02+a32);
  if (res[0]!=0) res[0][0]=a02;
  if (res[0]!=0) res[0][1]=a15;
  a32=(a14*a01);
  a50=arg[2]? arg[2][24] : 0;
  a27=(a30-a31);
  a16=arg[2]? arg[2][36] : 0;
  a19=arg[2]? arg[2][37] : 0;
  a29=(a06*a13);
  a52=(a19+a29);
  a46=(a14*a01);
  a46=(a46*a05);
  a52=(a52+a46);
  a36=(a14*a01);
  a36=(a36*a09);
  a52=(a52+a36);
  a52=(a16*a52);
  a27=(a27-a52);
  a27=(a27+a33);
  a27=(a27+a34);
  a27=(a27+a35);
  a33=(a27*a12);
  a48=(a48+a33);
  a33=casadi_sq(a48);
  a27=(a27*a13);
  a27=(a27-a41);
  a41=casadi_sq(a27);
  a41=(a33+a41);
  a52=(a50*a41);
  a28=1.;
  a38=casadi_sq(a27);
  a33=(a33/a38);
  a33=(a28+a33);
  a33=sqrt(a33);
  a38=(1./a33);
  a44=(a38/a27);
  a44=(a44*a48);
  a44=(a44*a13);
  a53=(a12/a33);
  a44=(a44-a53);
  a52=(a52*a44);
  a53=arg[2]? arg[2][25] : 0;
  a43=arg[1]? arg[1][0] : 0;
  a53=(a53+a43);
  a43=(a48/a27);
  a43=atan(a43);
  a53=(a53+a43);
  a52=(a52*a53);
  a25=arg[2]? arg[2][23] : 0;
  a45=arg[2]? arg[2][22] : 0;
  a22=casadi_sq(a53);
  a45=(a45*a22);
  a25=(a25+a45);
  a45=(a25*a41);
  a22=(a13/a33);
  a03=(a38/a27);
  a03=(a03*a48);
  a03=(a03*a12);
  a22=(a22+a03);
  a45=(a45*a22);
  a52=(a52-a45);
  a32=(a32*a52);
  a32=(a32*a05);
  a45=(a14*a01);
  a03=arg[2]? arg[2][28] : 0;
  a26=arg[1]? arg[1][1] : 0;
  a54=arg[2]? arg[2][16] : 0;
  a47=(a54*a13);
  a47=(a47-a49);
  a42=(a10*a47);
  a42=(a37+a42);
  a42=(a42+a39);
  a42=(a42+a40);
  a51=(a42*a13);
  a57=(a30-a31);
  a54=(a54*a12);
  a07=(a54+a29);
  a10=(a10*a07);
  a57=(a57+a10);
  a54=(a19+a54);
  a54=(a54+a29);
  a54=(a54+a46);
  a54=(a54+a36);
  a54=(a16*a54);
  a57=(a57-a54);
  a57=(a57+a34);
  a57=(a57+a35);
  a54=(a57*a12);
  a51=(a51+a54);
  a57=(a57*a13);
  a42=(a42*a12);
  a57=(a57-a42);
  a42=(a51/a57);
  a42=atan(a42);
  a26=(a26+a42);
  a42=(a03*a26);
  a54=casadi_sq(a51);
  a10=casadi_sq(a57);
  a10=(a54+a10);
  a42=(a42*a10);
  a21=casadi_sq(a57);
  a54=(a54/a21);
  a54=(a28+a54);
  a54=sqrt(a54);
  a21=(1./a54);
  a61=(a21/a57);
  a61=(a61*a51);
  a61=(a61*a13);
  a62=(a12/a54);
  a61=(a61-a62);
  a42=(a42*a61);
  a61=arg[2]? arg[2][27] : 0;
  a62=arg[2]? arg[2][26] : 0;
  a63=casadi_sq(a26);
  a62=(a62*a63);
  a61=(a61+a62);
  a62=(a61*a10);
  a63=(a13/a54);
  a64=(a21/a57);
  a64=(a64*a51);
  a64=(a64*a12);
  a63=(a63+a64);
  a62=(a62*a63);
  a42=(a42-a62);
  a45=(a45*a42);
  a45=(a45*a05);
  a32=(a32+a45);
  a45=(a00*a01);
  a25=(a25*a41);
  a33=(a12/a33);
  a38=(a38/a27);
  a38=(a38*a48);
  a38=(a38*a13);
  a33=(a33-a38);
  a25=(a25*a33);
  a50=(a50*a41);
  a50=(a50*a22);
  a50=(a50*a53);
  a25=(a25-a50);
  a45=(a45*a25);
  a45=(a45*a04);
  a32=(a32+a45);
  a45=(a00*a01);
  a61=(a61*a10);
  a54=(a12/a54);
  a21=(a21/a57);
  a21=(a21*a51);
  a21=(a21*a13);
  a54=(a54-a21);
  a61=(a61*a54);
  a03=(a03*a26);
  a03=(a03*a10);
  a03=(a03*a63);
  a61=(a61-a03);
  a45=(a45*a61);
  a45=(a45*a04);
  a32=(a32+a45);
  a45=(a59*a17);
  a03=arg[2]? arg[2][18] : 0;
  a63=arg[2]? arg[2][17] : 0;
  a10=(a37+a39);
  a26=(a10*a05);
  a54=(a30-a31);
  a21=(a19+a46);
  a21=(a16*a21);
  a54=(a54-a21);
  a54=(a54+a34);
  a21=(a54*a04);
  a26=(a26+a21);
  a54=(a54*a05);
  a10=(a10*a04);
  a54=(a54-a10);
  a10=(a26/a54);
  a10=atan(a10);
  a10=casadi_sq(a10);
  a10=(a63*a10);
  a10=(a03+a10);
  a45=(a45*a10);
  a21=casadi_sq(a26);
  a51=casadi_sq(a54);
  a51=(a21+a51);
  a45=(a45*a51);
  a57=casadi_sq(a54);
  a21=(a21/a57);
  a21=(a28+a21);
  a21=sqrt(a21);
  a57=(a04/a21);
  a50=(1./a21);
  a53=(a50/a54);
  a53=(a53*a26);
  a53=(a53*a05);
  a57=(a57-a53);
  a45=(a45*a57);
  a45=(a45*a04);
  a32=(a32+a45);
  a45=(a59*a17);
  a37=(a37+a39);
  a37=(a37+a40);
  a40=(a37*a09);
  a30=(a30-a31);
  a19=(a19+a46);
  a19=(a19+a36);
  a16=(a16*a19);
  a30=(a30-a16);
  a30=(a30+a34);
  a30=(a30+a35);
  a35=(a30*a08);
  a40=(a40+a35);
  a30=(a30*a09);
  a37=(a37*a08);
  a30=(a30-a37);
  a37=(a40/a30);
  a37=atan(a37);
  a37=casadi_sq(a37);
  a63=(a63*a37);
  a03=(a03+a63);
  a45=(a45*a03);
  a63=casadi_sq(a40);
  a37=casadi_sq(a30);
  a37=(a63+a37);
  a45=(a45*a37);
  a35=casadi_sq(a30);
  a63=(a63/a35);
  a28=(a28+a63);
  a28=sqrt(a28);
  a63=(a08/a28);
  a35=(1./a28);
  a34=(a35/a30);
  a34=(a34*a40);
  a34=(a34*a09);
  a63=(a63-a34);
  a45=(a45*a63);
  a45=(a45*a04);
  a32=(a32+a45);
  a45=(a20*a17);
  a45=(a45*a10);
  a45=(a45*a51);
  a21=(a05/a21);
  a50=(a50/a54);
  a50=(a50*a26);
  a50=(a50*a04);
  a21=(a21+a50);
  a45=(a45*a21);
  a45=(a45*a05);
  a32=(a32-a45);
  a45=(a20*a17);
  a45=(a45*a03);
  a45=(a45*a37);
  a28=(a09/a28);
  a35=(a35/a30);
  a35=(a35*a40);
  a35=(a35*a08);
  a28=(a28+a35);
  a45=(a45*a28);
  a45=(a45*a05);
  a32=(a32-a45);
  a45=arg[2]? arg[2][29] : 0;
  a35=(a14*a45);
  a35=(a35*a01);
  a35=(a35*a41);
  a35=(a35*a44);
  a35=(a35*a43);
  a35=(a35*a05);
  a32=(a32+a35);
  a35=(a00*a45);
  a35=(a35*a01);
  a35=(a35*a41);
  a35=(a35*a22);
  a35=(a35*a43);
  a35=(a35*a04);
  a32=(a32-a35);
  a23=(a32/a23);
  a35=(a14*a01);
  a35=(a35*a52);
  a35=(a35*a09);
  a04=(a14*a01);
  a04=(a04*a42);
  a04=(a04*a09);
  a35=(a35+a04);
  a04=(a00*a01);
  a04=(a04*a25);
  a04=(a04*a08);
  a35=(a35+a04);
  a04=(a00*a01);
  a04=(a04*a61);
  a04=(a04*a08);
  a35=(a35+a04);
  a59=(a59*a17);
  a59=(a59*a03);
  a59=(a59*a37);
  a59=(a59*a63);
  a59=(a59*a08);
  a35=(a35+a59);
  a20=(a20*a17);
  a20=(a20*a03);
  a20=(a20*a37);
  a20=(a20*a28);
  a20=(a20*a09);
  a35=(a35-a20);
  a14=(a14*a45);
  a14=(a14*a01);
  a14=(a14*a41);
  a14=(a14*a44);
  a14=(a14*a43);
  a14=(a14*a09);
  a35=(a35+a14);
  a00=(a00*a45);
  a00=(a00*a01);
  a00=(a00*a41);
  a00=(a00*a22);
  a00=(a00*a43);
  a00=(a00*a08);
  a35=(a35-a00);
  a00=(a55*a32);
  a35=(a35-a00);
  a60=(a35/a60);
  a47=(a47*a61);
  a07=(a07*a42);
  a47=(a47+a07);
  a52=(a06*a52);
  a52=(a52*a13);
  a47=(a47+a52);
  a06=(a06*a25);
  a06=(a06*a12);
  a47=(a47-a06);
  a06=(a45*a41);
  a25=arg[2]? arg[2][30] : 0;
  a12=(a25*a12);
  a29=(a29-a12);
  a06=(a06*a29);
  a06=(a06*a44);
  a06=(a06*a43);
  a47=(a47+a06);
  a45=(a45*a41);
  a25=(a25*a13);
  a25=(a25+a49);
  a45=(a45*a25);
  a45=(a45*a22);
  a45=(a45*a43);
  a47=(a47+a45);
  a32=(a18*a32);
  a47=(a47-a32);
  a35=(a58*a35);
  a47=(a47-a35);
  a47=(a47/a56);
  a58=(a58*a47);
  a60=(a60-a58);
  a55=(a55*a60);
  a23=(a23-a55);
  a18=(a18*a47);
  a23=(a23-a18);
  a11=(a11*a23);
  a24=(a24*a60);
  a11=(a11+a24);
  a49=(a49*a47);
  a11=(a11-a49);
  if (res[1]!=0) res[1][0]=a11;
  if (res[1]!=0) res[1][1]=a47;
  a02=(a02+a11);
  if (res[2]!=0) res[2][0]=a02;
  a15=(a15+a47);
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

/* tuv_n2_T:(x[6],p[40])->(z[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[1]? arg[1][37] : 0;
  a1=arg[1]? arg[1][15] : 0;
  a2=arg[0]? arg[0][2] : 0;
  a3=cos(a2);
  a3=(a1*a3);
  a0=(a0+a3);
  a3=5.0000000000000000e-01;
  a4=arg[1]? arg[1][0] : 0;
  a5=(a3*a4);
  a6=arg[0]? arg[0][0] : 0;
  a7=cos(a6);
  a5=(a5*a7);
  a0=(a0+a5);
  a3=(a3*a4);
  a5=arg[0]? arg[0][1] : 0;
  a7=cos(a5);
  a3=(a3*a7);
  a0=(a0+a3);
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a2;
  a0=arg[1]? arg[1][38] : 0;
  a3=arg[0]? arg[0][5] : 0;
  a1=(a1*a3);
  a2=sin(a2);
  a1=(a1*a2);
  a0=(a0-a1);
  a1=-5.0000000000000000e-01;
  a2=(a1*a4);
  a7=arg[0]? arg[0][3] : 0;
  a2=(a2*a7);
  a6=sin(a6);
  a2=(a2*a6);
  a0=(a0+a2);
  a1=(a1*a4);
  a4=arg[0]? arg[0][4] : 0;
  a1=(a1*a4);
  a5=sin(a5);
  a1=(a1*a5);
  a0=(a0+a1);
  if (res[0]!=0) res[0][2]=a0;
  if (res[0]!=0) res[0][3]=a3;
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

/* tuv_n2_energy:(x[6],p[40])->(kinetic,potential) */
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
  a08=arg[1]? arg[1][35] : 0;
  a09=(a07-a08);
  a10=arg[1]? arg[1][15] : 0;
  a11=(a10*a01);
  a12=arg[0]? arg[0][2] : 0;
  a13=cos(a12);
  a11=(a11*a13);
  a09=(a09+a11);
  a11=arg[1]? arg[1][0] : 0;
  a14=(a00*a11);
  a15=arg[0]? arg[0][3] : 0;
  a14=(a14*a15);
  a16=arg[0]? arg[0][0] : 0;
  a17=cos(a16);
  a14=(a14*a17);
  a09=(a09+a14);
  a18=(a00*a11);
  a19=arg[0]? arg[0][4] : 0;
  a18=(a18*a19);
  a20=arg[0]? arg[0][1] : 0;
  a21=cos(a20);
  a18=(a18*a21);
  a09=(a09+a18);
  a22=(a09*a13);
  a23=arg[1]? arg[1][38] : 0;
  a24=(a10*a01);
  a12=sin(a12);
  a24=(a24*a12);
  a24=(a23-a24);
  a25=-5.0000000000000000e-01;
  a26=(a25*a11);
  a26=(a26*a15);
  a16=sin(a16);
  a26=(a26*a16);
  a24=(a24+a26);
  a16=(a25*a11);
  a16=(a16*a19);
  a20=sin(a20);
  a16=(a16*a20);
  a24=(a24+a16);
  a20=(a24*a12);
  a22=(a22-a20);
  a20=(a04*a22);
  a03=(a03+a20);
  a20=arg[1]? arg[1][13] : 0;
  a19=arg[1]? arg[1][6] : 0;
  a15=(a05*a19);
  a20=(a20-a15);
  a24=(a24*a13);
  a09=(a09*a12);
  a24=(a24+a09);
  a09=(a20*a24);
  a03=(a03+a09);
  a02=(a02*a03);
  a04=(a01*a04);
  a03=arg[1]? arg[1][10] : 0;
  a03=(a03+a05);
  a03=(a03*a22);
  a04=(a04+a03);
  a04=(a00*a04);
  a04=(a04*a22);
  a02=(a02+a04);
  a01=(a01*a20);
  a20=arg[1]? arg[1][12] : 0;
  a20=(a20+a05);
  a20=(a20*a24);
  a01=(a01+a20);
  a01=(a00*a01);
  a01=(a01*a24);
  a02=(a02+a01);
  a01=2.5000000000000000e-01;
  a24=(a01*a11);
  a20=arg[1]? arg[1][2] : 0;
  a04=arg[1]? arg[1][1] : 0;
  a20=(a20+a04);
  a24=(a24*a20);
  a22=(a23+a26);
  a22=casadi_sq(a22);
  a03=(a07-a08);
  a03=(a03+a14);
  a03=casadi_sq(a03);
  a22=(a22+a03);
  a24=(a24*a22);
  a02=(a02+a24);
  a01=(a01*a11);
  a01=(a01*a20);
  a23=(a23+a26);
  a23=(a23+a16);
  a23=casadi_sq(a23);
  a07=(a07-a08);
  a07=(a07+a14);
  a07=(a07+a18);
  a07=casadi_sq(a07);
  a23=(a23+a07);
  a01=(a01*a23);
  a02=(a02+a01);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[1]? arg[1][31] : 0;
  a01=(a02*a05);
  a19=(a19*a12);
  a10=(a10*a13);
  a19=(a19-a10);
  a06=(a06*a13);
  a19=(a19-a06);
  a06=(a25*a11);
  a06=(a06*a17);
  a19=(a19+a06);
  a25=(a25*a11);
  a25=(a25*a21);
  a19=(a19+a25);
  a01=(a01*a19);
  a19=arg[1]? arg[1][9] : 0;
  a21=arg[1]? arg[1][8] : 0;
  a21=(a21*a12);
  a21=(a21-a10);
  a21=(a21+a06);
  a21=(a21+a25);
  a21=(a19*a21);
  a10=arg[1]? arg[1][37] : 0;
  a04=(a02*a04);
  a12=arg[1]? arg[1][3] : 0;
  a04=(a04-a12);
  a12=(a11*a04);
  a12=(a12-a19);
  a02=(a02*a05);
  a12=(a12+a02);
  a10=(a10*a12);
  a21=(a21+a10);
  a01=(a01-a21);
  a00=(a00*a11);
  a00=(a00*a04);
  a06=(a06+a25);
  a00=(a00*a06);
  a01=(a01+a00);
  a00=-2.5000000000000000e-01;
  a11=casadi_sq(a11);
  a00=(a00*a11);
  a00=(a00*a04);
  a00=(a00*a17);
  a01=(a01+a00);
  if (res[1]!=0) res[1][0]=a01;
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

/* tuv_n2_flow:(x[6],p[40])->(vx[4]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[1]? arg[1][33] : 0;
  a01=arg[1]? arg[1][35] : 0;
  a02=(a00-a01);
  a03=arg[1]? arg[1][36] : 0;
  a04=arg[1]? arg[1][37] : 0;
  a05=5.0000000000000000e-01;
  a06=arg[1]? arg[1][0] : 0;
  a07=(a05*a06);
  a08=arg[0]? arg[0][0] : 0;
  a09=cos(a08);
  a07=(a07*a09);
  a10=(a04+a07);
  a10=(a03*a10);
  a02=(a02-a10);
  a10=(a05*a06);
  a11=arg[0]? arg[0][3] : 0;
  a10=(a10*a11);
  a10=(a10*a09);
  a02=(a02+a10);
  a02=(a02*a09);
  a09=arg[1]? arg[1][38] : 0;
  a12=-5.0000000000000000e-01;
  a13=(a12*a06);
  a13=(a13*a11);
  a08=sin(a08);
  a13=(a13*a08);
  a11=(a09+a13);
  a11=(a11*a08);
  a02=(a02-a11);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00-a01);
  a11=(a04+a07);
  a08=(a05*a06);
  a14=arg[0]? arg[0][1] : 0;
  a15=cos(a14);
  a08=(a08*a15);
  a11=(a11+a08);
  a11=(a03*a11);
  a02=(a02-a11);
  a02=(a02+a10);
  a05=(a05*a06);
  a11=arg[0]? arg[0][4] : 0;
  a05=(a05*a11);
  a05=(a05*a15);
  a02=(a02+a05);
  a02=(a02*a15);
  a15=(a09+a13);
  a12=(a12*a06);
  a12=(a12*a11);
  a14=sin(a14);
  a12=(a12*a14);
  a15=(a15+a12);
  a15=(a15*a14);
  a02=(a02-a15);
  if (res[0]!=0) res[0][1]=a02;
  a02=(a00-a01);
  a15=arg[1]? arg[1][15] : 0;
  a14=arg[0]? arg[0][2] : 0;
  a11=cos(a14);
  a06=(a15*a11);
  a16=(a04+a06);
  a16=(a16+a07);
  a16=(a16+a08);
  a16=(a03*a16);
  a02=(a02-a16);
  a16=arg[0]? arg[0][5] : 0;
  a17=(a15*a16);
  a17=(a17*a11);
  a02=(a02+a17);
  a02=(a02+a10);
  a02=(a02+a05);
  a02=(a02*a11);
  a17=(a15*a16);
  a14=sin(a14);
  a17=(a17*a14);
  a17=(a09-a17);
  a17=(a17+a13);
  a17=(a17+a12);
  a17=(a17*a14);
  a02=(a02-a17);
  if (res[0]!=0) res[0][2]=a02;
  a00=(a00-a01);
  a01=arg[1]? arg[1][16] : 0;
  a02=(a01*a14);
  a17=(a02+a06);
  a17=(a16*a17);
  a00=(a00+a17);
  a04=(a04+a02);
  a04=(a04+a06);
  a04=(a04+a07);
  a04=(a04+a08);
  a03=(a03*a04);
  a00=(a00-a03);
  a00=(a00+a10);
  a00=(a00+a05);
  a00=(a00*a11);
  a01=(a01*a11);
  a15=(a15*a14);
  a01=(a01-a15);
  a16=(a16*a01);
  a09=(a09+a16);
  a09=(a09+a13);
  a09=(a09+a12);
  a09=(a09*a14);
  a00=(a00-a09);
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

/* tuv_n2_tension:(x[6],u[2],p[40])->(T[2],F_tow[2],F_vehicle[2]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102;
  a000=arg[0]? arg[0][5] : 0;
  a001=arg[2]? arg[2][11] : 0;
  a002=arg[2]? arg[2][4] : 0;
  a003=arg[2]? arg[2][7] : 0;
  a004=(a002*a003);
  a005=(a001+a004);
  a006=(a000*a005);
  a007=arg[2]? arg[2][10] : 0;
  a007=(a007+a002);
  a008=arg[2]? arg[2][33] : 0;
  a009=arg[2]? arg[2][35] : 0;
  a010=(a008-a009);
  a011=arg[2]? arg[2][15] : 0;
  a012=(a011*a000);
  a013=arg[0]? arg[0][2] : 0;
  a014=cos(a013);
  a012=(a012*a014);
  a010=(a010+a012);
  a015=5.0000000000000000e-01;
  a016=arg[2]? arg[2][0] : 0;
  a017=(a015*a016);
  a018=arg[0]? arg[0][3] : 0;
  a017=(a017*a018);
  a019=arg[0]? arg[0][0] : 0;
  a020=cos(a019);
  a017=(a017*a020);
  a010=(a010+a017);
  a021=(a015*a016);
  a022=arg[0]? arg[0][4] : 0;
  a021=(a021*a022);
  a023=arg[0]? arg[0][1] : 0;
  a024=cos(a023);
  a021=(a021*a024);
  a010=(a010+a021);
  a025=(a010*a014);
  a026=arg[2]? arg[2][38] : 0;
  a027=(a011*a000);
  a013=sin(a013);
  a027=(a027*a013);
  a027=(a026-a027);
  a028=-5.0000000000000000e-01;
  a029=(a028*a016);
  a029=(a029*a018);
  a019=sin(a019);
  a029=(a029*a019);
  a027=(a027+a029);
  a030=(a028*a016);
  a030=(a030*a022);
  a023=sin(a023);
  a030=(a030*a023);
  a027=(a027+a030);
  a031=(a027*a013);
  a032=(a025-a031);
  a032=(a007*a032);
  a006=(a006+a032);
  a032=(a018*a020);
  a032=(a032*a014);
  a033=(a018*a019);
  a033=(a033*a013);
  a032=(a032+a033);
  a032=(a006*a032);
  a033=arg[2]? arg[2][13] : 0;
  a034=arg[2]? arg[2][6] : 0;
  a035=(a002*a034);
  a033=(a033-a035);
  a035=(a000*a033);
  a036=arg[2]? arg[2][12] : 0;
  a036=(a036+a002);
  a037=(a027*a014);
  a038=(a010*a013);
  a038=(a037+a038);
  a038=(a036*a038);
  a035=(a035+a038);
  a038=(a018*a020);
  a038=(a038*a013);
  a039=(a018*a014);
  a039=(a039*a019);
  a038=(a038-a039);
  a038=(a035*a038);
  a032=(a032+a038);
  a038=arg[2]? arg[2][23] : 0;
  a039=arg[2]? arg[2][22] : 0;
  a040=arg[2]? arg[2][25] : 0;
  a041=arg[1]? arg[1][0] : 0;
  a040=(a040+a041);
  a041=(a008-a009);
  a042=arg[2]? arg[2][36] : 0;
  a043=arg[2]? arg[2][37] : 0;
  a044=(a011*a014);
  a045=(a043+a044);
  a046=(a015*a016);
  a046=(a046*a020);
  a045=(a045+a046);
  a047=(a015*a016);
  a047=(a047*a024);
  a045=(a045+a047);
  a045=(a042*a045);
  a041=(a041-a045);
  a041=(a041+a012);
  a041=(a041+a017);
  a041=(a041+a021);
  a012=(a041*a013);
  a037=(a037+a012);
  a041=(a041*a014);
  a041=(a041-a031);
  a012=(a037/a041);
  a012=atan(a012);
  a040=(a040+a012);
  a045=casadi_sq(a040);
  a039=(a039*a045);
  a038=(a038+a039);
  a039=casadi_sq(a037);
  a045=casadi_sq(a041);
  a045=(a039+a045);
  a048=(a038*a045);
  a049=1.;
  a050=casadi_sq(a041);
  a039=(a039/a050);
  a039=(a049+a039);
  a039=sqrt(a039);
  a050=(a013/a039);
  a051=(1./a039);
  a052=(a051/a041);
  a052=(a052*a037);
  a052=(a052*a014);
  a050=(a050-a052);
  a048=(a048*a050);
  a052=arg[2]? arg[2][24] : 0;
  a053=(a052*a045);
  a054=(a014/a039);
  a055=(a051/a041);
  a055=(a055*a037);
  a055=(a055*a013);
  a054=(a054+a055);
  a053=(a053*a054);
  a053=(a053*a040);
  a048=(a048-a053);
  a053=(a048*a020);
  a032=(a032+a053);
  a053=(a052*a045);
  a051=(a051/a041);
  a051=(a051*a037);
  a051=(a051*a014);
  a039=(a013/a039);
  a051=(a051-a039);
  a053=(a053*a051);
  a053=(a053*a040);
  a039=(a038*a045);
  a039=(a039*a054);
  a053=(a053-a039);
  a039=(a053*a019);
  a032=(a032+a039);
  a039=arg[2]? arg[2][27] : 0;
  a037=arg[2]? arg[2][26] : 0;
  a041=arg[1]? arg[1][1] : 0;
  a055=arg[2]? arg[2][16] : 0;
  a056=(a055*a014);
  a057=(a011*a013);
  a056=(a056-a057);
  a058=(a000*a056);
  a058=(a026+a058);
  a058=(a058+a029);
  a058=(a058+a030);
  a059=(a058*a014);
  a060=(a008-a009);
  a055=(a055*a013);
  a061=(a055+a044);
  a062=(a000*a061);
  a060=(a060+a062);
  a055=(a043+a055);
  a055=(a055+a044);
  a055=(a055+a046);
  a055=(a055+a047);
  a055=(a042*a055);
  a060=(a060-a055);
  a060=(a060+a017);
  a060=(a060+a021);
  a055=(a060*a013);
  a059=(a059+a055);
  a060=(a060*a014);
  a058=(a058*a013);
  a060=(a060-a058);
  a058=(a059/a060);
  a058=atan(a058);
  a041=(a041+a058);
  a058=casadi_sq(a041);
  a037=(a037*a058);
  a039=(a039+a037);
  a037=casadi_sq(a059);
  a058=casadi_sq(a060);
  a058=(a037+a058);
  a055=(a039*a058);
  a062=casadi_sq(a060);
  a037=(a037/a062);
  a037=(a049+a037);
  a037=sqrt(a037);
  a062=(a013/a037);
  a063=(1./a037);
  a064=(a063/a060);
  a064=(a064*a059);
  a064=(a064*a014);
  a062=(a062-a064);
  a055=(a055*a062);
  a064=arg[2]? arg[2][28] : 0;
  a065=(a064*a041);
  a065=(a065*a058);
  a066=(a014/a037);
  a067=(a063/a060);
  a067=(a067*a059);
  a067=(a067*a013);
  a066=(a066+a067);
  a065=(a065*a066);
  a055=(a055-a065);
  a065=(a055*a020);
  a032=(a032+a065);
  a065=(a064*a041);
  a065=(a065*a058);
  a063=(a063/a060);
  a063=(a063*a059);
  a063=(a063*a014);
  a037=(a013/a037);
  a063=(a063-a037);
  a065=(a065*a063);
  a037=(a039*a058);
  a037=(a037*a066);
  a065=(a065-a037);
  a037=(a065*a019);
  a032=(a032+a037);
  a037=arg[2]? arg[2][9] : 0;
  a059=(a037*a020);
  a032=(a032-a059);
  a059=(a020*a014);
  a060=(a019*a013);
  a059=(a059+a060);
  a060=(a018*a059);
  a067=(a020*a014);
  a068=(a019*a013);
  a067=(a067+a068);
  a067=(a000*a067);
  a060=(a060-a067);
  a060=(a060*a006);
  a032=(a032-a060);
  a060=(a020*a013);
  a067=(a014*a019);
  a060=(a060-a067);
  a060=(a018*a060);
  a067=(a014*a019);
  a068=(a020*a013);
  a067=(a067-a068);
  a068=(a000*a067);
  a060=(a060+a068);
  a060=(a060*a035);
  a032=(a032-a060);
  a060=(a011*a013);
  a068=arg[2]? arg[2][8] : 0;
  a068=(a068*a014);
  a068=(a060+a068);
  a068=(a037*a068);
  a069=arg[2]? arg[2][31] : 0;
  a070=(a069*a002);
  a034=(a034*a014);
  a060=(a060+a034);
  a003=(a003*a013);
  a060=(a060+a003);
  a070=(a070*a060);
  a068=(a068-a070);
  a070=arg[2]? arg[2][34] : 0;
  a060=(a070*a014);
  a003=(a015*a016);
  a003=(a003*a018);
  a003=(a003*a020);
  a003=(a003*a013);
  a034=(a028*a016);
  a034=(a034*a018);
  a034=(a034*a014);
  a034=(a034*a019);
  a003=(a003+a034);
  a034=(a018*a003);
  a071=(a060+a034);
  a072=(a015*a016);
  a072=(a072*a022);
  a072=(a072*a024);
  a072=(a072*a013);
  a073=(a028*a016);
  a073=(a073*a022);
  a073=(a073*a014);
  a073=(a073*a023);
  a072=(a072+a073);
  a073=(a022*a072);
  a071=(a071+a073);
  a027=(a027*a014);
  a010=(a010*a013);
  a027=(a027+a010);
  a010=(a000*a027);
  a071=(a071-a010);
  a074=arg[2]? arg[2][39] : 0;
  a075=(a074*a013);
  a071=(a071-a075);
  a076=(a005*a071);
  a077=(a070*a013);
  a078=(a028*a016);
  a078=(a078*a018);
  a078=(a078*a020);
  a078=(a078*a014);
  a079=(a028*a016);
  a079=(a079*a018);
  a079=(a079*a019);
  a079=(a079*a013);
  a078=(a078+a079);
  a079=(a018*a078);
  a080=(a077+a079);
  a081=(a028*a016);
  a081=(a081*a022);
  a081=(a081*a024);
  a081=(a081*a014);
  a082=(a028*a016);
  a082=(a082*a022);
  a082=(a082*a023);
  a082=(a082*a013);
  a081=(a081+a082);
  a082=(a022*a081);
  a080=(a080+a082);
  a025=(a025-a031);
  a031=(a011*a000);
  a083=casadi_sq(a014);
  a031=(a031*a083);
  a025=(a025-a031);
  a031=(a011*a000);
  a083=casadi_sq(a013);
  a031=(a031*a083);
  a025=(a025-a031);
  a031=(a000*a025);
  a080=(a080+a031);
  a083=(a074*a014);
  a080=(a080+a083);
  a084=(a033*a080);
  a076=(a076+a084);
  a027=(a006*a027);
  a076=(a076+a027);
  a025=(a035*a025);
  a076=(a076-a025);
  a025=(a007*a011);
  a025=(a025*a071);
  a076=(a076+a025);
  a068=(a068-a076);
  a076=(a015*a016);
  a076=(a076*a020);
  a076=(a076*a013);
  a025=(a028*a016);
  a025=(a025*a014);
  a025=(a025*a019);
  a076=(a076+a025);
  a025=(a033*a076);
  a027=(a015*a016);
  a027=(a027*a020);
  a027=(a027*a014);
  a084=(a015*a016);
  a084=(a084*a019);
  a084=(a084*a013);
  a027=(a027+a084);
  a001=(a001+a004);
  a004=(a007*a011);
  a001=(a001+a004);
  a004=(a027*a001);
  a025=(a025+a004);
  a004=casadi_sq(a027);
  a004=(a004*a007);
  a084=casadi_sq(a076);
  a084=(a084*a036);
  a004=(a004+a084);
  a084=arg[2]? arg[2][2] : 0;
  a085=arg[2]? arg[2][1] : 0;
  a084=(a084+a085);
  a086=(a016*a084);
  a087=2.5000000000000000e-01;
  a088=casadi_sq(a016);
  a089=(a087*a088);
  a086=(a086*a089);
  a004=(a004+a086);
  a025=(a025/a004);
  a086=(a015*a037);
  a086=(a086*a016);
  a086=(a086*a019);
  a089=(a028*a088);
  a085=(a069*a085);
  a090=arg[2]? arg[2][3] : 0;
  a085=(a085-a090);
  a089=(a089*a085);
  a089=(a089*a019);
  a086=(a086+a089);
  a089=(a028*a016);
  a089=(a089*a069);
  a089=(a089*a002);
  a089=(a089*a019);
  a086=(a086+a089);
  a089=(a018*a076);
  a090=(a015*a016);
  a090=(a090*a014);
  a090=(a090*a019);
  a091=(a028*a016);
  a091=(a091*a020);
  a091=(a091*a013);
  a090=(a090+a091);
  a090=(a000*a090);
  a089=(a089+a090);
  a089=(a089*a006);
  a090=(a028*a016);
  a090=(a090*a020);
  a090=(a090*a014);
  a091=(a028*a016);
  a091=(a091*a019);
  a091=(a091*a013);
  a090=(a090+a091);
  a090=(a018*a090);
  a091=(a000*a027);
  a090=(a090+a091);
  a090=(a090*a035);
  a089=(a089+a090);
  a003=(a006*a003);
  a089=(a089-a003);
  a078=(a035*a078);
  a089=(a089-a078);
  a078=(a007*a027);
  a078=(a078*a071);
  a089=(a089+a078);
  a078=(a036*a076);
  a078=(a078*a080);
  a089=(a089+a078);
  a078=(a015*a016);
  a078=(a078*a084);
  a003=(a015*a016);
  a090=(a028*a016);
  a018=casadi_sq(a018);
  a090=(a090*a018);
  a090=(a090*a019);
  a091=(a070+a090);
  a003=(a003*a091);
  a003=(a003*a020);
  a091=(a028*a016);
  a092=(a028*a016);
  a092=(a092*a018);
  a092=(a092*a020);
  a018=(a074+a092);
  a091=(a091*a018);
  a091=(a091*a019);
  a003=(a003+a091);
  a078=(a078*a003);
  a089=(a089+a078);
  a078=(a015*a016);
  a078=(a078*a084);
  a003=(a015*a016);
  a091=(a070+a090);
  a018=(a028*a016);
  a093=casadi_sq(a022);
  a018=(a018*a093);
  a018=(a018*a023);
  a091=(a091+a018);
  a003=(a003*a091);
  a003=(a003*a020);
  a094=(a028*a016);
  a095=(a074+a092);
  a096=(a028*a016);
  a096=(a096*a093);
  a096=(a096*a024);
  a095=(a095+a096);
  a094=(a094*a095);
  a094=(a094*a019);
  a003=(a003+a094);
  a078=(a078*a003);
  a089=(a089+a078);
  a086=(a086-a089);
  a089=(a025*a086);
  a068=(a068-a089);
  a089=(a015*a016);
  a089=(a089*a024);
  a089=(a089*a013);
  a078=(a028*a016);
  a078=(a078*a014);
  a078=(a078*a023);
  a089=(a089+a078);
  a078=(a033*a089);
  a003=(a015*a016);
  a003=(a003*a024);
  a003=(a003*a014);
  a094=(a015*a016);
  a094=(a094*a023);
  a094=(a094*a013);
  a003=(a003+a094);
  a094=(a003*a001);
  a078=(a078+a094);
  a094=(a007*a027);
  a094=(a094*a003);
  a093=(a036*a076);
  a093=(a093*a089);
  a094=(a094+a093);
  a093=(a015*a016);
  a093=(a093*a084);
  a097=(a087*a088);
  a097=(a097*a020);
  a097=(a097*a024);
  a098=(a087*a088);
  a098=(a098*a019);
  a098=(a098*a023);
  a097=(a097+a098);
  a093=(a093*a097);
  a094=(a094+a093);
  a094=(a094/a004);
  a093=(a025*a094);
  a093=(a093*a004);
  a078=(a078-a093);
  a093=casadi_sq(a003);
  a093=(a093*a007);
  a097=casadi_sq(a089);
  a097=(a097*a036);
  a093=(a093+a097);
  a097=(a015*a016);
  a097=(a097*a084);
  a098=(a087*a088);
  a097=(a097*a098);
  a093=(a093+a097);
  a097=casadi_sq(a094);
  a097=(a097*a004);
  a093=(a093-a097);
  a078=(a078/a093);
  a097=(a015*a037);
  a097=(a097*a016);
  a097=(a097*a023);
  a098=-2.5000000000000000e-01;
  a099=(a098*a088);
  a099=(a099*a085);
  a099=(a099*a023);
  a097=(a097+a099);
  a099=(a028*a016);
  a099=(a099*a069);
  a099=(a099*a002);
  a099=(a099*a023);
  a097=(a097+a099);
  a099=(a022*a089);
  a100=(a015*a016);
  a100=(a100*a014);
  a100=(a100*a023);
  a101=(a028*a016);
  a101=(a101*a024);
  a101=(a101*a013);
  a100=(a100+a101);
  a100=(a000*a100);
  a099=(a099+a100);
  a099=(a099*a006);
  a100=(a028*a016);
  a100=(a100*a024);
  a100=(a100*a014);
  a101=(a028*a016);
  a101=(a101*a023);
  a101=(a101*a013);
  a100=(a100+a101);
  a100=(a022*a100);
  a101=(a000*a003);
  a100=(a100+a101);
  a100=(a100*a035);
  a099=(a099+a100);
  a072=(a006*a072);
  a099=(a099-a072);
  a081=(a035*a081);
  a099=(a099-a081);
  a081=(a007*a003);
  a081=(a081*a071);
  a099=(a099+a081);
  a081=(a036*a089);
  a081=(a081*a080);
  a099=(a099+a081);
  a081=(a015*a016);
  a081=(a081*a084);
  a080=(a015*a016);
  a080=(a080*a091);
  a080=(a080*a024);
  a091=(a028*a016);
  a091=(a091*a095);
  a091=(a091*a023);
  a080=(a080+a091);
  a081=(a081*a080);
  a099=(a099+a081);
  a097=(a097-a099);
  a099=(a094*a086);
  a097=(a097-a099);
  a099=(a078*a097);
  a068=(a068-a099);
  a099=arg[2]? arg[2][5] : 0;
  a081=arg[2]? arg[2][14] : 0;
  a099=(a099+a081);
  a081=(a005*a011);
  a099=(a099+a081);
  a001=(a011*a001);
  a099=(a099+a001);
  a001=casadi_sq(a025);
  a001=(a001*a004);
  a099=(a099-a001);
  a001=casadi_sq(a078);
  a001=(a001*a093);
  a099=(a099-a001);
  a068=(a068/a099);
  a056=(a056*a055);
  a061=(a061*a065);
  a056=(a056+a061);
  a061=(a011*a053);
  a061=(a061*a014);
  a056=(a056+a061);
  a061=(a011*a048);
  a061=(a061*a013);
  a056=(a056-a061);
  a061=arg[2]? arg[2][29] : 0;
  a001=(a061*a045);
  a081=arg[2]? arg[2][30] : 0;
  a080=(a081*a013);
  a044=(a044-a080);
  a001=(a001*a044);
  a001=(a001*a051);
  a001=(a001*a012);
  a056=(a056+a001);
  a001=(a061*a045);
  a081=(a081*a014);
  a081=(a081+a057);
  a001=(a001*a081);
  a001=(a001*a054);
  a001=(a001*a012);
  a056=(a056+a001);
  a001=(a015*a016);
  a001=(a001*a053);
  a001=(a001*a020);
  a081=(a015*a016);
  a081=(a081*a065);
  a081=(a081*a020);
  a001=(a001+a081);
  a081=(a028*a016);
  a081=(a081*a048);
  a081=(a081*a019);
  a001=(a001+a081);
  a081=(a028*a016);
  a081=(a081*a055);
  a081=(a081*a019);
  a001=(a001+a081);
  a081=(a098*a088);
  a057=arg[2]? arg[2][18] : 0;
  a044=arg[2]? arg[2][17] : 0;
  a080=(a026+a029);
  a091=(a080*a020);
  a095=(a008-a009);
  a071=(a043+a046);
  a071=(a042*a071);
  a095=(a095-a071);
  a095=(a095+a017);
  a071=(a095*a019);
  a091=(a091+a071);
  a095=(a095*a020);
  a080=(a080*a019);
  a095=(a095-a080);
  a080=(a091/a095);
  a080=atan(a080);
  a080=casadi_sq(a080);
  a080=(a044*a080);
  a080=(a057+a080);
  a081=(a081*a080);
  a071=casadi_sq(a091);
  a072=casadi_sq(a095);
  a072=(a071+a072);
  a081=(a081*a072);
  a100=casadi_sq(a095);
  a071=(a071/a100);
  a071=(a049+a071);
  a071=sqrt(a071);
  a100=(a019/a071);
  a101=(1./a071);
  a102=(a101/a095);
  a102=(a102*a091);
  a102=(a102*a020);
  a100=(a100-a102);
  a081=(a081*a100);
  a081=(a081*a019);
  a001=(a001+a081);
  a081=(a098*a088);
  a026=(a026+a029);
  a026=(a026+a030);
  a030=(a026*a024);
  a008=(a008-a009);
  a043=(a043+a046);
  a043=(a043+a047);
  a042=(a042*a043);
  a008=(a008-a042);
  a008=(a008+a017);
  a008=(a008+a021);
  a021=(a008*a023);
  a030=(a030+a021);
  a008=(a008*a024);
  a026=(a026*a023);
  a008=(a008-a026);
  a026=(a030/a008);
  a026=atan(a026);
  a026=casadi_sq(a026);
  a044=(a044*a026);
  a057=(a057+a044);
  a081=(a081*a057);
  a044=casadi_sq(a030);
  a026=casadi_sq(a008);
  a026=(a044+a026);
  a081=(a081*a026);
  a021=casadi_sq(a008);
  a044=(a044/a021);
  a049=(a049+a044);
  a049=sqrt(a049);
  a044=(a023/a049);
  a021=(1./a049);
  a017=(a021/a008);
  a017=(a017*a030);
  a017=(a017*a024);
  a044=(a044-a017);
  a081=(a081*a044);
  a081=(a081*a019);
  a001=(a001+a081);
  a081=(a087*a088);
  a081=(a081*a080);
  a081=(a081*a072);
  a071=(a020/a071);
  a101=(a101/a095);
  a101=(a101*a091);
  a101=(a101*a019);
  a071=(a071+a101);
  a081=(a081*a071);
  a081=(a081*a020);
  a001=(a001-a081);
  a081=(a087*a088);
  a081=(a081*a057);
  a081=(a081*a026);
  a049=(a024/a049);
  a021=(a021/a008);
  a021=(a021*a030);
  a021=(a021*a023);
  a049=(a049+a021);
  a081=(a081*a049);
  a081=(a081*a020);
  a001=(a001-a081);
  a081=(a015*a061);
  a081=(a081*a016);
  a081=(a081*a045);
  a081=(a081*a051);
  a081=(a081*a012);
  a081=(a081*a020);
  a001=(a001+a081);
  a081=(a028*a061);
  a081=(a081*a016);
  a081=(a081*a045);
  a081=(a081*a054);
  a081=(a081*a012);
  a081=(a081*a019);
  a001=(a001-a081);
  a081=(a025*a001);
  a056=(a056-a081);
  a081=(a015*a016);
  a081=(a081*a053);
  a081=(a081*a024);
  a021=(a015*a016);
  a021=(a021*a065);
  a021=(a021*a024);
  a081=(a081+a021);
  a021=(a028*a016);
  a021=(a021*a048);
  a021=(a021*a023);
  a081=(a081+a021);
  a021=(a028*a016);
  a021=(a021*a055);
  a021=(a021*a023);
  a081=(a081+a021);
  a098=(a098*a088);
  a098=(a098*a057);
  a098=(a098*a026);
  a098=(a098*a044);
  a098=(a098*a023);
  a081=(a081+a098);
  a087=(a087*a088);
  a087=(a087*a057);
  a087=(a087*a026);
  a087=(a087*a049);
  a087=(a087*a024);
  a081=(a081-a087);
  a087=(a015*a061);
  a087=(a087*a016);
  a087=(a087*a045);
  a087=(a087*a051);
  a087=(a087*a012);
  a087=(a087*a024);
  a081=(a081+a087);
  a087=(a028*a061);
  a087=(a087*a016);
  a087=(a087*a045);
  a087=(a087*a054);
  a087=(a087*a012);
  a087=(a087*a023);
  a081=(a081-a087);
  a087=(a094*a001);
  a081=(a081-a087);
  a087=(a078*a081);
  a056=(a056-a087);
  a056=(a056/a099);
  a099=(a068+a056);
  a005=(a099*a005);
  a060=(a060+a034);
  a060=(a060+a073);
  a060=(a060-a010);
  a086=(a086/a004);
  a097=(a097/a093);
  a010=(a078*a068);
  a097=(a097-a010);
  a010=(a094*a097);
  a086=(a086-a010);
  a068=(a025*a068);
  a086=(a086-a068);
  a001=(a001/a004);
  a081=(a081/a093);
  a078=(a078*a056);
  a081=(a081-a078);
  a094=(a094*a081);
  a001=(a001-a094);
  a025=(a025*a056);
  a001=(a001-a025);
  a086=(a086+a001);
  a027=(a086*a027);
  a060=(a060+a027);
  a097=(a097+a081);
  a003=(a097*a003);
  a060=(a060+a003);
  a011=(a099*a011);
  a060=(a060+a011);
  a060=(a060-a075);
  a007=(a007*a060);
  a005=(a005+a007);
  a067=(a005*a067);
  a032=(a032-a067);
  a099=(a099*a033);
  a077=(a077+a079);
  a077=(a077+a082);
  a077=(a077+a031);
  a076=(a086*a076);
  a077=(a077+a076);
  a089=(a097*a089);
  a077=(a077+a089);
  a077=(a077+a083);
  a036=(a036*a077);
  a099=(a099+a036);
  a059=(a099*a059);
  a032=(a032-a059);
  a059=(a016*a085);
  a059=(a059*a020);
  a032=(a032+a059);
  a059=(a069*a002);
  a059=(a059*a020);
  a032=(a032+a059);
  a059=(a028*a016);
  a059=(a059*a084);
  a036=(a015*a016);
  a036=(a036*a086);
  a036=(a036*a020);
  a077=(a070+a036);
  a077=(a077+a090);
  a077=(a077*a019);
  a083=(a028*a016);
  a083=(a083*a086);
  a083=(a083*a019);
  a086=(a074+a083);
  a086=(a086+a092);
  a086=(a086*a020);
  a077=(a077+a086);
  a059=(a059*a077);
  a032=(a032+a059);
  a059=(a028*a016);
  a059=(a059*a084);
  a070=(a070+a036);
  a036=(a015*a016);
  a036=(a036*a097);
  a036=(a036*a024);
  a070=(a070+a036);
  a070=(a070+a090);
  a070=(a070+a018);
  a018=(a070*a019);
  a074=(a074+a083);
  a083=(a028*a016);
  a083=(a083*a097);
  a083=(a083*a023);
  a074=(a074+a083);
  a074=(a074+a092);
  a074=(a074+a096);
  a096=(a074*a020);
  a018=(a018+a096);
  a059=(a059*a018);
  a032=(a032+a059);
  a059=(a061*a045);
  a059=(a059*a054);
  a059=(a059*a012);
  a059=(a059*a020);
  a032=(a032-a059);
  a059=(a061*a045);
  a059=(a059*a051);
  a059=(a059*a012);
  a059=(a059*a019);
  a032=(a032+a059);
  a059=(a015*a016);
  a059=(a059*a080);
  a059=(a059*a072);
  a059=(a059*a100);
  a059=(a059*a020);
  a032=(a032+a059);
  a059=(a015*a016);
  a059=(a059*a080);
  a059=(a059*a072);
  a059=(a059*a071);
  a059=(a059*a019);
  a032=(a032-a059);
  a059=(a015*a016);
  a059=(a059*a057);
  a059=(a059*a026);
  a059=(a059*a044);
  a059=(a059*a020);
  a032=(a032+a059);
  a059=(a015*a016);
  a059=(a059*a057);
  a059=(a059*a026);
  a059=(a059*a049);
  a059=(a059*a019);
  a032=(a032-a059);
  if (res[0]!=0) res[0][0]=a032;
  a059=(a022*a024);
  a059=(a059*a014);
  a071=(a022*a023);
  a071=(a071*a013);
  a059=(a059+a071);
  a059=(a006*a059);
  a071=(a022*a024);
  a071=(a071*a013);
  a072=(a022*a014);
  a072=(a072*a023);
  a071=(a071-a072);
  a071=(a035*a071);
  a059=(a059+a071);
  a048=(a048*a024);
  a059=(a059+a048);
  a053=(a053*a023);
  a059=(a059+a053);
  a055=(a055*a024);
  a059=(a059+a055);
  a065=(a065*a023);
  a059=(a059+a065);
  a065=(a037*a024);
  a059=(a059-a065);
  a065=(a024*a014);
  a055=(a023*a013);
  a065=(a065+a055);
  a055=(a022*a065);
  a053=(a024*a014);
  a048=(a023*a013);
  a053=(a053+a048);
  a053=(a000*a053);
  a055=(a055-a053);
  a055=(a055*a006);
  a059=(a059-a055);
  a055=(a024*a013);
  a053=(a014*a023);
  a055=(a055-a053);
  a022=(a022*a055);
  a055=(a014*a023);
  a053=(a024*a013);
  a055=(a055-a053);
  a053=(a000*a055);
  a022=(a022+a053);
  a022=(a022*a035);
  a059=(a059-a022);
  a055=(a005*a055);
  a059=(a059-a055);
  a065=(a099*a065);
  a059=(a059-a065);
  a065=(a069*a002);
  a065=(a065*a024);
  a059=(a059+a065);
  a065=(a015*a016);
  a065=(a065*a085);
  a065=(a065*a024);
  a059=(a059+a065);
  a028=(a028*a016);
  a028=(a028*a084);
  a070=(a070*a023);
  a074=(a074*a024);
  a070=(a070+a074);
  a028=(a028*a070);
  a059=(a059+a028);
  a028=(a061*a045);
  a028=(a028*a054);
  a028=(a028*a012);
  a028=(a028*a024);
  a059=(a059-a028);
  a028=(a061*a045);
  a028=(a028*a051);
  a028=(a028*a012);
  a028=(a028*a023);
  a059=(a059+a028);
  a028=(a015*a016);
  a028=(a028*a057);
  a028=(a028*a026);
  a028=(a028*a044);
  a028=(a028*a024);
  a059=(a059+a028);
  a015=(a015*a016);
  a015=(a015*a057);
  a015=(a015*a026);
  a015=(a015*a049);
  a015=(a015*a023);
  a059=(a059-a015);
  if (res[0]!=0) res[0][1]=a059;
  a019=(a032*a019);
  if (res[1]!=0) res[1][0]=a019;
  a032=(a032*a020);
  if (res[1]!=0) res[1][1]=a032;
  a032=(a005*a014);
  a020=(a099*a013);
  a032=(a032+a020);
  a020=(a000*a035);
  a020=(a020*a014);
  a032=(a032+a020);
  a020=(a000*a006);
  a020=(a020*a013);
  a032=(a032-a020);
  a020=(a038*a045);
  a020=(a020*a054);
  a032=(a032+a020);
  a020=(a039*a058);
  a020=(a020*a066);
  a032=(a032+a020);
  a020=(a052*a045);
  a020=(a020*a051);
  a020=(a020*a040);
  a032=(a032-a020);
  a020=(a064*a041);
  a020=(a020*a058);
  a020=(a020*a063);
  a032=(a032-a020);
  a020=(a061*a045);
  a020=(a020*a051);
  a020=(a020*a012);
  a032=(a032-a020);
  if (res[2]!=0) res[2][0]=a032;
  a099=(a099*a014);
  a037=(a037+a099);
  a069=(a069*a002);
  a037=(a037-a069);
  a005=(a005*a013);
  a037=(a037-a005);
  a006=(a000*a006);
  a006=(a006*a014);
  a037=(a037-a006);
  a000=(a000*a035);
  a000=(a000*a013);
  a037=(a037-a000);
  a038=(a038*a045);
  a038=(a038*a050);
  a037=(a037-a038);
  a039=(a039*a058);
  a039=(a039*a062);
  a037=(a037-a039);
  a052=(a052*a045);
  a052=(a052*a054);
  a052=(a052*a040);
  a037=(a037+a052);
  a064=(a064*a041);
  a064=(a064*a058);
  a064=(a064*a066);
  a037=(a037+a064);
  a061=(a061*a045);
  a061=(a061*a054);
  a061=(a061*a012);
  a037=(a037+a061);
  if (res[2]!=0) res[2][1]=a037;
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


