/* GENERATED FILE: do NOT edit by hand.
 * Model functions of the tuvgen towed-underwater-vehicle model, n = 3 cable segments.
 * Generator: derive/emit.py (tuvgen generator 1); inputs: derive/lagrange.py, derive/to_casadi.py, derive/emit.py, tuvgen/data/parameters.toml; option aoa=atan.
 * SymPy 1.14.0, CasADi 3.8.2.
 * Regenerate with: make derive N=3
 * State x = (x_1..x_n, x_{n+1}, xd_1..xd_{n+1}) [rad, rad/s]; u = (u1, u2) [rad];
 * p in the order of tuvgen/data/parameters.toml (listed in manifest.json beside this file).
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) tuv_n3_ ## ID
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
CASADI_SYMBOL_EXPORT void tuv_n3_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int tuv_n3_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int tuv_n3_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {8, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {31, 1, 1};
static const casadi_int casadi_s3[3] = {4, 4, 1};
static const casadi_int casadi_s4[3] = {4, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};
static const casadi_int casadi_s6[3] = {5, 1, 1};

/* tuv_n3_ode:(x[8],u[2],p[31])->(xdot[8]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67;
  a00=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][6] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=arg[0]? arg[0][7] : 0;
  if (res[0]!=0) res[0][3]=a03;
  a04=-3.3333333333333331e-01;
  a05=arg[2]? arg[2][0] : 0;
  a06=casadi_sq(a05);
  a07=(a04*a06);
  a08=arg[2]? arg[2][28] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a10=(a08*a09);
  a11=arg[2]? arg[2][3] : 0;
  a10=(a10-a11);
  a07=(a07*a10);
  a11=arg[0]? arg[0][0] : 0;
  a12=sin(a11);
  a07=(a07*a12);
  a13=3.3333333333333331e-01;
  a14=arg[2]? arg[2][9] : 0;
  a15=(a13*a14);
  a15=(a15*a05);
  a15=(a15*a12);
  a07=(a07+a15);
  a15=(a04*a05);
  a15=(a15*a08);
  a16=arg[2]? arg[2][4] : 0;
  a15=(a15*a16);
  a15=(a15*a12);
  a07=(a07+a15);
  a15=(a04*a05);
  a11=cos(a11);
  a15=(a15*a11);
  a17=arg[0]? arg[0][3] : 0;
  a18=cos(a17);
  a15=(a15*a18);
  a19=(a04*a05);
  a19=(a19*a12);
  a17=sin(a17);
  a19=(a19*a17);
  a15=(a15+a19);
  a15=(a00*a15);
  a19=(a13*a05);
  a19=(a19*a11);
  a19=(a19*a18);
  a20=(a13*a05);
  a20=(a20*a12);
  a20=(a20*a17);
  a19=(a19+a20);
  a20=(a03*a19);
  a15=(a15+a20);
  a20=arg[2]? arg[2][13] : 0;
  a21=arg[2]? arg[2][6] : 0;
  a22=(a16*a21);
  a20=(a20-a22);
  a22=(a03*a20);
  a23=arg[2]? arg[2][12] : 0;
  a23=(a23+a16);
  a24=(a04*a05);
  a24=(a24*a00);
  a24=(a24*a12);
  a25=arg[2]? arg[2][15] : 0;
  a26=(a25*a03);
  a26=(a26*a17);
  a26=(a24-a26);
  a27=(a04*a05);
  a27=(a27*a01);
  a28=arg[0]? arg[0][1] : 0;
  a29=sin(a28);
  a27=(a27*a29);
  a26=(a26+a27);
  a30=(a04*a05);
  a30=(a30*a02);
  a31=arg[0]? arg[0][2] : 0;
  a32=sin(a31);
  a30=(a30*a32);
  a26=(a26+a30);
  a33=(a26*a18);
  a34=arg[2]? arg[2][29] : 0;
  a35=(a25*a03);
  a35=(a35*a18);
  a35=(a34+a35);
  a36=(a13*a05);
  a36=(a36*a00);
  a36=(a36*a11);
  a35=(a35+a36);
  a37=(a13*a05);
  a37=(a37*a01);
  a28=cos(a28);
  a37=(a37*a28);
  a35=(a35+a37);
  a38=(a13*a05);
  a38=(a38*a02);
  a31=cos(a31);
  a38=(a38*a31);
  a35=(a35+a38);
  a39=(a35*a17);
  a33=(a33+a39);
  a39=(a23*a33);
  a22=(a22+a39);
  a15=(a15*a22);
  a39=(a04*a05);
  a39=(a39*a18);
  a39=(a39*a12);
  a40=(a13*a05);
  a40=(a40*a11);
  a40=(a40*a17);
  a39=(a39+a40);
  a40=(a00*a39);
  a41=(a04*a05);
  a41=(a41*a11);
  a41=(a41*a17);
  a42=(a13*a05);
  a42=(a42*a18);
  a42=(a42*a12);
  a41=(a41+a42);
  a41=(a03*a41);
  a40=(a40+a41);
  a41=arg[2]? arg[2][11] : 0;
  a42=arg[2]? arg[2][7] : 0;
  a43=(a16*a42);
  a44=(a41+a43);
  a45=(a03*a44);
  a46=arg[2]? arg[2][10] : 0;
  a46=(a46+a16);
  a47=(a35*a18);
  a48=(a26*a17);
  a49=(a47-a48);
  a50=(a46*a49);
  a45=(a45+a50);
  a40=(a40*a45);
  a15=(a15+a40);
  a40=(a04*a05);
  a40=(a40*a00);
  a40=(a40*a18);
  a40=(a40*a12);
  a50=(a13*a05);
  a50=(a50*a00);
  a50=(a50*a11);
  a50=(a50*a17);
  a40=(a40+a50);
  a50=(a45*a40);
  a15=(a15-a50);
  a50=(a04*a05);
  a50=(a50*a00);
  a50=(a50*a11);
  a50=(a50*a18);
  a51=(a04*a05);
  a51=(a51*a00);
  a51=(a51*a12);
  a51=(a51*a17);
  a50=(a50+a51);
  a51=(a22*a50);
  a15=(a15-a51);
  a51=(a46*a19);
  a52=arg[2]? arg[2][30] : 0;
  a53=(a52*a18);
  a40=(a00*a40);
  a53=(a53+a40);
  a40=(a04*a05);
  a40=(a40*a01);
  a40=(a40*a18);
  a40=(a40*a29);
  a54=(a13*a05);
  a54=(a54*a01);
  a54=(a54*a28);
  a54=(a54*a17);
  a40=(a40+a54);
  a54=(a01*a40);
  a53=(a53+a54);
  a54=(a04*a05);
  a54=(a54*a02);
  a54=(a54*a18);
  a54=(a54*a32);
  a55=(a13*a05);
  a55=(a55*a02);
  a55=(a55*a31);
  a55=(a55*a17);
  a54=(a54+a55);
  a55=(a02*a54);
  a53=(a53+a55);
  a26=(a26*a18);
  a35=(a35*a17);
  a26=(a26+a35);
  a35=(a03*a26);
  a53=(a53-a35);
  a51=(a51*a53);
  a15=(a15+a51);
  a51=(a23*a39);
  a35=(a52*a17);
  a50=(a00*a50);
  a35=(a35+a50);
  a50=(a04*a05);
  a50=(a50*a01);
  a50=(a50*a28);
  a50=(a50*a18);
  a55=(a04*a05);
  a55=(a55*a01);
  a55=(a55*a29);
  a55=(a55*a17);
  a50=(a50+a55);
  a55=(a01*a50);
  a35=(a35+a55);
  a55=(a04*a05);
  a55=(a55*a02);
  a55=(a55*a31);
  a55=(a55*a18);
  a56=(a04*a05);
  a56=(a56*a02);
  a56=(a56*a32);
  a56=(a56*a17);
  a55=(a55+a56);
  a56=(a02*a55);
  a35=(a35+a56);
  a47=(a47-a48);
  a48=(a25*a03);
  a56=casadi_sq(a18);
  a48=(a48*a56);
  a47=(a47-a48);
  a48=(a25*a03);
  a56=casadi_sq(a17);
  a48=(a48*a56);
  a47=(a47-a48);
  a48=(a03*a47);
  a35=(a35+a48);
  a51=(a51*a35);
  a15=(a15+a51);
  a51=(a13*a05);
  a48=arg[2]? arg[2][2] : 0;
  a48=(a48+a09);
  a51=(a51*a48);
  a09=(a04*a05);
  a56=(a04*a05);
  a57=casadi_sq(a00);
  a56=(a56*a57);
  a56=(a56*a11);
  a58=(a04*a05);
  a59=casadi_sq(a01);
  a58=(a58*a59);
  a58=(a58*a28);
  a60=(a56+a58);
  a09=(a09*a60);
  a09=(a09*a12);
  a61=(a13*a05);
  a62=(a04*a05);
  a62=(a62*a57);
  a62=(a62*a12);
  a63=(a52+a62);
  a64=(a04*a05);
  a64=(a64*a59);
  a64=(a64*a29);
  a63=(a63+a64);
  a61=(a61*a63);
  a61=(a61*a11);
  a09=(a09+a61);
  a51=(a51*a09);
  a15=(a15+a51);
  a51=(a13*a05);
  a51=(a51*a48);
  a09=(a04*a05);
  a56=(a56+a58);
  a58=(a04*a05);
  a61=casadi_sq(a02);
  a58=(a58*a61);
  a58=(a58*a31);
  a56=(a56+a58);
  a09=(a09*a56);
  a09=(a09*a12);
  a58=(a13*a05);
  a59=(a52+a62);
  a59=(a59+a64);
  a64=(a04*a05);
  a64=(a64*a61);
  a64=(a64*a32);
  a59=(a59+a64);
  a58=(a58*a59);
  a58=(a58*a11);
  a09=(a09+a58);
  a51=(a51*a09);
  a15=(a15+a51);
  a51=(a13*a05);
  a51=(a51*a48);
  a09=(a13*a05);
  a52=(a52+a62);
  a09=(a09*a52);
  a09=(a09*a11);
  a52=1.1111111111111110e-01;
  a62=(a52*a06);
  a62=(a62*a57);
  a62=(a62*a11);
  a62=(a62*a12);
  a09=(a09+a62);
  a51=(a51*a09);
  a15=(a15+a51);
  a07=(a07-a15);
  a15=casadi_sq(a39);
  a15=(a15*a23);
  a51=casadi_sq(a19);
  a51=(a51*a46);
  a15=(a15+a51);
  a51=(a05*a48);
  a09=(a52*a06);
  a51=(a51*a09);
  a15=(a15+a51);
  a51=(a07/a15);
  a09=(a46*a19);
  a62=(a13*a05);
  a62=(a62*a28);
  a62=(a62*a18);
  a57=(a13*a05);
  a57=(a57*a29);
  a57=(a57*a17);
  a62=(a62+a57);
  a09=(a09*a62);
  a57=(a23*a39);
  a58=(a04*a05);
  a58=(a58*a18);
  a58=(a58*a29);
  a64=(a13*a05);
  a64=(a64*a28);
  a64=(a64*a17);
  a58=(a58+a64);
  a57=(a57*a58);
  a09=(a09+a57);
  a57=6.6666666666666663e-01;
  a64=(a57*a05);
  a64=(a64*a48);
  a61=(a52*a06);
  a61=(a61*a11);
  a61=(a61*a28);
  a65=(a52*a06);
  a65=(a65*a12);
  a65=(a65*a29);
  a61=(a61+a65);
  a64=(a64*a61);
  a09=(a09+a64);
  a09=(a09/a15);
  a64=-2.2222222222222221e-01;
  a64=(a64*a06);
  a64=(a64*a10);
  a64=(a64*a29);
  a61=(a13*a14);
  a61=(a61*a05);
  a61=(a61*a29);
  a64=(a64+a61);
  a61=(a04*a05);
  a61=(a61*a08);
  a61=(a61*a16);
  a61=(a61*a29);
  a64=(a64+a61);
  a61=(a04*a05);
  a61=(a61*a28);
  a61=(a61*a18);
  a65=(a04*a05);
  a65=(a65*a29);
  a65=(a65*a17);
  a61=(a61+a65);
  a61=(a01*a61);
  a65=(a03*a62);
  a61=(a61+a65);
  a61=(a61*a22);
  a01=(a01*a58);
  a65=(a04*a05);
  a65=(a65*a28);
  a65=(a65*a17);
  a66=(a13*a05);
  a66=(a66*a18);
  a66=(a66*a29);
  a65=(a65+a66);
  a65=(a03*a65);
  a01=(a01+a65);
  a01=(a01*a45);
  a61=(a61+a01);
  a40=(a45*a40);
  a61=(a61-a40);
  a50=(a22*a50);
  a61=(a61-a50);
  a50=(a46*a62);
  a50=(a50*a53);
  a61=(a61+a50);
  a50=(a23*a58);
  a50=(a50*a35);
  a61=(a61+a50);
  a50=(a13*a05);
  a50=(a50*a48);
  a40=(a04*a05);
  a40=(a40*a60);
  a40=(a40*a29);
  a60=(a13*a05);
  a60=(a60*a63);
  a60=(a60*a28);
  a40=(a40+a60);
  a50=(a50*a40);
  a61=(a61+a50);
  a50=(a13*a05);
  a50=(a50*a48);
  a40=(a04*a05);
  a40=(a40*a56);
  a40=(a40*a29);
  a60=(a13*a05);
  a60=(a60*a59);
  a60=(a60*a28);
  a40=(a40+a60);
  a50=(a50*a40);
  a61=(a61+a50);
  a64=(a64-a61);
  a61=(a09*a07);
  a64=(a64-a61);
  a61=casadi_sq(a58);
  a61=(a61*a23);
  a50=casadi_sq(a62);
  a50=(a50*a46);
  a61=(a61+a50);
  a57=(a57*a05);
  a57=(a57*a48);
  a50=(a52*a06);
  a57=(a57*a50);
  a61=(a61+a57);
  a57=casadi_sq(a09);
  a57=(a57*a15);
  a61=(a61-a57);
  a57=(a64/a61);
  a50=(a46*a62);
  a40=(a13*a05);
  a40=(a40*a31);
  a40=(a40*a18);
  a60=(a13*a05);
  a60=(a60*a32);
  a60=(a60*a17);
  a40=(a40+a60);
  a50=(a50*a40);
  a60=(a23*a58);
  a63=(a04*a05);
  a63=(a63*a18);
  a63=(a63*a32);
  a01=(a13*a05);
  a01=(a01*a31);
  a01=(a01*a17);
  a63=(a63+a01);
  a60=(a60*a63);
  a50=(a50+a60);
  a60=(a13*a05);
  a60=(a60*a48);
  a01=(a52*a06);
  a01=(a01*a28);
  a01=(a01*a31);
  a65=(a52*a06);
  a65=(a65*a29);
  a65=(a65*a32);
  a01=(a01+a65);
  a60=(a60*a01);
  a50=(a50+a60);
  a60=(a46*a19);
  a60=(a60*a40);
  a01=(a23*a39);
  a01=(a01*a63);
  a60=(a60+a01);
  a01=(a13*a05);
  a01=(a01*a48);
  a65=(a52*a06);
  a65=(a65*a11);
  a65=(a65*a31);
  a66=(a52*a06);
  a66=(a66*a12);
  a66=(a66*a32);
  a65=(a65+a66);
  a01=(a01*a65);
  a60=(a60+a01);
  a60=(a60/a15);
  a01=(a60*a09);
  a01=(a01*a15);
  a50=(a50-a01);
  a50=(a50/a61);
  a01=-1.1111111111111110e-01;
  a65=(a01*a06);
  a65=(a65*a10);
  a65=(a65*a32);
  a10=(a13*a14);
  a10=(a10*a05);
  a10=(a10*a32);
  a65=(a65+a10);
  a10=(a04*a05);
  a10=(a10*a08);
  a10=(a10*a16);
  a10=(a10*a32);
  a65=(a65+a10);
  a10=(a04*a05);
  a10=(a10*a31);
  a10=(a10*a18);
  a66=(a04*a05);
  a66=(a66*a32);
  a66=(a66*a17);
  a10=(a10+a66);
  a10=(a02*a10);
  a66=(a03*a40);
  a10=(a10+a66);
  a10=(a10*a22);
  a02=(a02*a63);
  a66=(a04*a05);
  a66=(a66*a31);
  a66=(a66*a17);
  a67=(a13*a05);
  a67=(a67*a18);
  a67=(a67*a32);
  a66=(a66+a67);
  a66=(a03*a66);
  a02=(a02+a66);
  a02=(a02*a45);
  a10=(a10+a02);
  a54=(a45*a54);
  a10=(a10-a54);
  a55=(a22*a55);
  a10=(a10-a55);
  a55=(a46*a40);
  a55=(a55*a53);
  a10=(a10+a55);
  a55=(a23*a63);
  a55=(a55*a35);
  a10=(a10+a55);
  a55=(a13*a05);
  a55=(a55*a48);
  a54=(a04*a05);
  a54=(a54*a56);
  a54=(a54*a32);
  a56=(a13*a05);
  a56=(a56*a59);
  a56=(a56*a31);
  a54=(a54+a56);
  a55=(a55*a54);
  a10=(a10+a55);
  a65=(a65-a10);
  a10=(a60*a07);
  a65=(a65-a10);
  a10=(a50*a64);
  a65=(a65-a10);
  a10=casadi_sq(a63);
  a10=(a10*a23);
  a23=casadi_sq(a40);
  a23=(a23*a46);
  a10=(a10+a23);
  a23=(a13*a05);
  a23=(a23*a48);
  a48=(a52*a06);
  a23=(a23*a48);
  a10=(a10+a23);
  a23=casadi_sq(a60);
  a23=(a23*a15);
  a10=(a10-a23);
  a23=casadi_sq(a50);
  a23=(a23*a61);
  a10=(a10-a23);
  a23=(a65/a10);
  a63=(a20*a63);
  a41=(a41+a43);
  a43=(a46*a25);
  a41=(a41+a43);
  a40=(a40*a41);
  a63=(a63+a40);
  a39=(a20*a39);
  a19=(a19*a41);
  a39=(a39+a19);
  a39=(a39/a15);
  a19=(a39*a60);
  a19=(a19*a15);
  a63=(a63-a19);
  a58=(a20*a58);
  a62=(a62*a41);
  a58=(a58+a62);
  a62=(a39*a09);
  a62=(a62*a15);
  a58=(a58-a62);
  a58=(a58/a61);
  a62=(a58*a50);
  a62=(a62*a61);
  a63=(a63-a62);
  a63=(a63/a10);
  a62=(a25*a17);
  a19=arg[2]? arg[2][8] : 0;
  a19=(a19*a18);
  a19=(a62+a19);
  a14=(a14*a19);
  a08=(a08*a16);
  a21=(a21*a18);
  a62=(a62+a21);
  a42=(a42*a17);
  a62=(a62+a42);
  a08=(a08*a62);
  a14=(a14-a08);
  a08=(a44*a53);
  a20=(a20*a35);
  a08=(a08+a20);
  a45=(a45*a26);
  a08=(a08+a45);
  a22=(a22*a47);
  a08=(a08-a22);
  a46=(a46*a25);
  a46=(a46*a53);
  a08=(a08+a46);
  a14=(a14-a08);
  a07=(a39*a07);
  a14=(a14-a07);
  a64=(a58*a64);
  a14=(a14-a64);
  a65=(a63*a65);
  a14=(a14-a65);
  a65=arg[2]? arg[2][5] : 0;
  a64=arg[2]? arg[2][14] : 0;
  a65=(a65+a64);
  a44=(a44*a25);
  a65=(a65+a44);
  a41=(a25*a41);
  a65=(a65+a41);
  a41=casadi_sq(a39);
  a41=(a41*a15);
  a65=(a65-a41);
  a41=casadi_sq(a58);
  a41=(a41*a61);
  a65=(a65-a41);
  a41=casadi_sq(a63);
  a41=(a41*a10);
  a65=(a65-a41);
  a14=(a14/a65);
  a41=(a63*a14);
  a23=(a23-a41);
  a41=(a50*a23);
  a57=(a57-a41);
  a41=(a58*a14);
  a57=(a57-a41);
  a41=(a09*a57);
  a51=(a51-a41);
  a41=(a60*a23);
  a51=(a51-a41);
  a41=(a39*a14);
  a51=(a51-a41);
  a41=(a04*a05);
  a44=arg[2]? arg[2][20] : 0;
  a64=arg[2]? arg[2][19] : 0;
  a07=arg[2]? arg[2][22] : 0;
  a08=arg[1]? arg[1][0] : 0;
  a07=(a07+a08);
  a08=(a33/a49);
  a08=atan(a08);
  a07=(a07+a08);
  a46=casadi_sq(a07);
  a64=(a64*a46);
  a44=(a44+a64);
  a64=casadi_sq(a33);
  a46=casadi_sq(a49);
  a46=(a64+a46);
  a53=(a44*a46);
  a22=1.;
  a47=casadi_sq(a49);
  a64=(a64/a47);
  a64=(a22+a64);
  a64=sqrt(a64);
  a47=(a17/a64);
  a45=(1./a64);
  a26=(a45/a49);
  a26=(a26*a33);
  a26=(a26*a18);
  a47=(a47-a26);
  a53=(a53*a47);
  a47=arg[2]? arg[2][21] : 0;
  a26=(a47*a46);
  a20=(a18/a64);
  a35=(a45/a49);
  a35=(a35*a33);
  a35=(a35*a17);
  a20=(a20+a35);
  a26=(a26*a20);
  a26=(a26*a07);
  a53=(a53-a26);
  a41=(a41*a53);
  a41=(a41*a12);
  a26=(a04*a05);
  a35=arg[2]? arg[2][24] : 0;
  a62=arg[2]? arg[2][23] : 0;
  a42=arg[1]? arg[1][1] : 0;
  a21=arg[2]? arg[2][16] : 0;
  a16=(a21*a18);
  a19=(a25*a17);
  a16=(a16-a19);
  a40=(a03*a16);
  a40=(a40+a24);
  a40=(a40+a27);
  a40=(a40+a30);
  a43=(a40*a18);
  a21=(a21*a17);
  a48=(a25*a18);
  a21=(a21+a48);
  a03=(a03*a21);
  a03=(a34+a03);
  a03=(a03+a36);
  a03=(a03+a37);
  a03=(a03+a38);
  a55=(a03*a17);
  a43=(a43+a55);
  a03=(a03*a18);
  a40=(a40*a17);
  a03=(a03-a40);
  a40=(a43/a03);
  a40=atan(a40);
  a42=(a42+a40);
  a40=casadi_sq(a42);
  a62=(a62*a40);
  a35=(a35+a62);
  a62=casadi_sq(a43);
  a40=casadi_sq(a03);
  a40=(a62+a40);
  a55=(a35*a40);
  a54=casadi_sq(a03);
  a62=(a62/a54);
  a62=(a22+a62);
  a62=sqrt(a62);
  a54=(a17/a62);
  a56=(1./a62);
  a59=(a56/a03);
  a59=(a59*a43);
  a59=(a59*a18);
  a54=(a54-a59);
  a55=(a55*a54);
  a54=arg[2]? arg[2][25] : 0;
  a59=(a54*a42);
  a59=(a59*a40);
  a02=(a18/a62);
  a66=(a56/a03);
  a66=(a66*a43);
  a66=(a66*a17);
  a02=(a02+a66);
  a59=(a59*a02);
  a55=(a55-a59);
  a26=(a26*a55);
  a26=(a26*a12);
  a41=(a41+a26);
  a26=(a13*a05);
  a47=(a47*a46);
  a45=(a45/a49);
  a45=(a45*a33);
  a45=(a45*a18);
  a64=(a17/a64);
  a45=(a45-a64);
  a47=(a47*a45);
  a47=(a47*a07);
  a44=(a44*a46);
  a44=(a44*a20);
  a47=(a47-a44);
  a26=(a26*a47);
  a26=(a26*a11);
  a41=(a41+a26);
  a26=(a13*a05);
  a54=(a54*a42);
  a54=(a54*a40);
  a56=(a56/a03);
  a56=(a56*a43);
  a56=(a56*a18);
  a62=(a17/a62);
  a56=(a56-a62);
  a54=(a54*a56);
  a35=(a35*a40);
  a35=(a35*a02);
  a54=(a54-a35);
  a26=(a26*a54);
  a26=(a26*a11);
  a41=(a41+a26);
  a26=(a01*a06);
  a35=arg[2]? arg[2][18] : 0;
  a02=arg[2]? arg[2][17] : 0;
  a40=(a34+a36);
  a56=(a40*a12);
  a62=(a04*a05);
  a62=(a62*a00);
  a62=(a62*a11);
  a62=(a62*a12);
  a56=(a56+a62);
  a40=(a40*a11);
  a62=(a13*a05);
  a62=(a62*a00);
  a00=casadi_sq(a12);
  a62=(a62*a00);
  a40=(a40+a62);
  a62=(a56/a40);
  a62=atan(a62);
  a62=casadi_sq(a62);
  a62=(a02*a62);
  a62=(a35+a62);
  a26=(a26*a62);
  a00=casadi_sq(a40);
  a43=casadi_sq(a56);
  a00=(a00+a43);
  a26=(a26*a00);
  a03=casadi_sq(a40);
  a43=(a43/a03);
  a43=(a22+a43);
  a43=sqrt(a43);
  a03=(a12/a43);
  a42=(1./a43);
  a44=(a42/a40);
  a44=(a44*a56);
  a44=(a44*a11);
  a03=(a03-a44);
  a26=(a26*a03);
  a26=(a26*a12);
  a41=(a41+a26);
  a26=(a01*a06);
  a03=(a24+a27);
  a44=(a03*a28);
  a07=(a34+a36);
  a07=(a07+a37);
  a64=(a07*a29);
  a44=(a44+a64);
  a07=(a07*a28);
  a03=(a03*a29);
  a07=(a07-a03);
  a03=(a44/a07);
  a03=atan(a03);
  a03=casadi_sq(a03);
  a03=(a02*a03);
  a03=(a35+a03);
  a26=(a26*a03);
  a64=casadi_sq(a44);
  a33=casadi_sq(a07);
  a33=(a64+a33);
  a26=(a26*a33);
  a49=casadi_sq(a07);
  a64=(a64/a49);
  a64=(a22+a64);
  a64=sqrt(a64);
  a49=(a29/a64);
  a59=(1./a64);
  a66=(a59/a07);
  a66=(a66*a44);
  a66=(a66*a28);
  a49=(a49-a66);
  a26=(a26*a49);
  a26=(a26*a12);
  a41=(a41+a26);
  a26=(a01*a06);
  a24=(a24+a27);
  a24=(a24+a30);
  a30=(a24*a31);
  a34=(a34+a36);
  a34=(a34+a37);
  a34=(a34+a38);
  a38=(a34*a32);
  a30=(a30+a38);
  a34=(a34*a31);
  a24=(a24*a32);
  a34=(a34-a24);
  a24=(a30/a34);
  a24=atan(a24);
  a24=casadi_sq(a24);
  a02=(a02*a24);
  a35=(a35+a02);
  a26=(a26*a35);
  a02=casadi_sq(a30);
  a24=casadi_sq(a34);
  a24=(a02+a24);
  a26=(a26*a24);
  a38=casadi_sq(a34);
  a02=(a02/a38);
  a22=(a22+a02);
  a22=sqrt(a22);
  a02=(a32/a22);
  a38=(1./a22);
  a37=(a38/a34);
  a37=(a37*a30);
  a37=(a37*a31);
  a02=(a02-a37);
  a26=(a26*a02);
  a26=(a26*a12);
  a41=(a41+a26);
  a26=(a52*a06);
  a26=(a26*a62);
  a26=(a26*a00);
  a43=(a11/a43);
  a42=(a42/a40);
  a42=(a42*a56);
  a42=(a42*a12);
  a43=(a43+a42);
  a26=(a26*a43);
  a26=(a26*a11);
  a41=(a41-a26);
  a26=(a52*a06);
  a26=(a26*a03);
  a26=(a26*a33);
  a64=(a28/a64);
  a59=(a59/a07);
  a59=(a59*a44);
  a59=(a59*a29);
  a64=(a64+a59);
  a26=(a26*a64);
  a26=(a26*a11);
  a41=(a41-a26);
  a26=(a52*a06);
  a26=(a26*a35);
  a26=(a26*a24);
  a22=(a31/a22);
  a38=(a38/a34);
  a38=(a38*a30);
  a38=(a38*a32);
  a22=(a22+a38);
  a26=(a26*a22);
  a26=(a26*a11);
  a41=(a41-a26);
  a26=arg[2]? arg[2][26] : 0;
  a38=(a04*a26);
  a38=(a38*a05);
  a38=(a38*a46);
  a38=(a38*a20);
  a38=(a38*a08);
  a38=(a38*a12);
  a41=(a41-a38);
  a38=(a13*a26);
  a38=(a38*a05);
  a38=(a38*a46);
  a38=(a38*a45);
  a38=(a38*a08);
  a38=(a38*a11);
  a41=(a41+a38);
  a15=(a41/a15);
  a38=(a04*a05);
  a38=(a38*a53);
  a38=(a38*a29);
  a11=(a04*a05);
  a11=(a11*a55);
  a11=(a11*a29);
  a38=(a38+a11);
  a11=(a13*a05);
  a11=(a11*a47);
  a11=(a11*a28);
  a38=(a38+a11);
  a11=(a13*a05);
  a11=(a11*a54);
  a11=(a11*a28);
  a38=(a38+a11);
  a11=(a01*a06);
  a11=(a11*a03);
  a11=(a11*a33);
  a11=(a11*a49);
  a11=(a11*a29);
  a38=(a38+a11);
  a11=(a01*a06);
  a11=(a11*a35);
  a11=(a11*a24);
  a11=(a11*a02);
  a11=(a11*a29);
  a38=(a38+a11);
  a11=(a52*a06);
  a11=(a11*a03);
  a11=(a11*a33);
  a11=(a11*a64);
  a11=(a11*a28);
  a38=(a38-a11);
  a11=(a52*a06);
  a11=(a11*a35);
  a11=(a11*a24);
  a11=(a11*a22);
  a11=(a11*a28);
  a38=(a38-a11);
  a11=(a04*a26);
  a11=(a11*a05);
  a11=(a11*a46);
  a11=(a11*a20);
  a11=(a11*a08);
  a11=(a11*a29);
  a38=(a38-a11);
  a11=(a13*a26);
  a11=(a11*a05);
  a11=(a11*a46);
  a11=(a11*a45);
  a11=(a11*a08);
  a11=(a11*a28);
  a38=(a38+a11);
  a11=(a09*a41);
  a38=(a38-a11);
  a61=(a38/a61);
  a11=(a04*a05);
  a11=(a11*a53);
  a11=(a11*a32);
  a28=(a04*a05);
  a28=(a28*a55);
  a28=(a28*a32);
  a11=(a11+a28);
  a28=(a13*a05);
  a28=(a28*a47);
  a28=(a28*a31);
  a11=(a11+a28);
  a28=(a13*a05);
  a28=(a28*a54);
  a28=(a28*a31);
  a11=(a11+a28);
  a01=(a01*a06);
  a01=(a01*a35);
  a01=(a01*a24);
  a01=(a01*a02);
  a01=(a01*a32);
  a11=(a11+a01);
  a52=(a52*a06);
  a52=(a52*a35);
  a52=(a52*a24);
  a52=(a52*a22);
  a52=(a52*a31);
  a11=(a11-a52);
  a04=(a04*a26);
  a04=(a04*a05);
  a04=(a04*a46);
  a04=(a04*a20);
  a04=(a04*a08);
  a04=(a04*a32);
  a11=(a11-a04);
  a13=(a13*a26);
  a13=(a13*a05);
  a13=(a13*a46);
  a13=(a13*a45);
  a13=(a13*a08);
  a13=(a13*a31);
  a11=(a11+a13);
  a13=(a60*a41);
  a11=(a11-a13);
  a13=(a50*a38);
  a11=(a11-a13);
  a10=(a11/a10);
  a16=(a16*a55);
  a21=(a21*a54);
  a16=(a16+a21);
  a47=(a25*a47);
  a47=(a47*a18);
  a16=(a16+a47);
  a25=(a25*a53);
  a25=(a25*a17);
  a16=(a16-a25);
  a25=(a26*a46);
  a53=arg[2]? arg[2][27] : 0;
  a17=(a53*a17);
  a48=(a48-a17);
  a25=(a25*a48);
  a25=(a25*a45);
  a25=(a25*a08);
  a16=(a16+a25);
  a26=(a26*a46);
  a53=(a53*a18);
  a53=(a53+a19);
  a26=(a26*a53);
  a26=(a26*a20);
  a26=(a26*a08);
  a16=(a16+a26);
  a41=(a39*a41);
  a16=(a16-a41);
  a38=(a58*a38);
  a16=(a16-a38);
  a11=(a63*a11);
  a16=(a16-a11);
  a16=(a16/a65);
  a63=(a63*a16);
  a10=(a10-a63);
  a50=(a50*a10);
  a61=(a61-a50);
  a58=(a58*a16);
  a61=(a61-a58);
  a09=(a09*a61);
  a15=(a15-a09);
  a60=(a60*a10);
  a15=(a15-a60);
  a39=(a39*a16);
  a15=(a15-a39);
  a51=(a51+a15);
  if (res[0]!=0) res[0][4]=a51;
  a57=(a57+a61);
  if (res[0]!=0) res[0][5]=a57;
  a23=(a23+a10);
  if (res[0]!=0) res[0][6]=a23;
  a14=(a14+a16);
  if (res[0]!=0) res[0][7]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_ode(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_ode_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_ode_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_ode_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_ode_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_ode_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_ode_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_ode_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_ode_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_ode_name_out(casadi_int i) {
  switch (i) {
    case 0: return "xdot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_ode_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_ode_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_ode_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_ode_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n3_eom:(x[8],u[2],p[31])->(E[4x4],F[4],tau_bg[4],tau_h[4]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62;
  a00=-3.3333333333333331e-01;
  a01=arg[2]? arg[2][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=cos(a03);
  a02=(a02*a04);
  a05=arg[0]? arg[0][0] : 0;
  a06=sin(a05);
  a02=(a02*a06);
  a07=3.3333333333333331e-01;
  a08=(a07*a01);
  a05=cos(a05);
  a08=(a08*a05);
  a03=sin(a03);
  a08=(a08*a03);
  a02=(a02+a08);
  a08=casadi_sq(a02);
  a09=arg[2]? arg[2][12] : 0;
  a10=arg[2]? arg[2][4] : 0;
  a09=(a09+a10);
  a08=(a08*a09);
  a11=(a07*a01);
  a11=(a11*a05);
  a11=(a11*a04);
  a12=(a07*a01);
  a12=(a12*a06);
  a12=(a12*a03);
  a11=(a11+a12);
  a12=casadi_sq(a11);
  a13=arg[2]? arg[2][10] : 0;
  a13=(a13+a10);
  a12=(a12*a13);
  a08=(a08+a12);
  a12=arg[2]? arg[2][2] : 0;
  a14=arg[2]? arg[2][1] : 0;
  a12=(a12+a14);
  a15=(a01*a12);
  a16=1.1111111111111110e-01;
  a17=casadi_sq(a01);
  a18=(a16*a17);
  a15=(a15*a18);
  a08=(a08+a15);
  if (res[0]!=0) res[0][0]=a08;
  a08=(a13*a11);
  a15=(a07*a01);
  a18=arg[0]? arg[0][1] : 0;
  a19=cos(a18);
  a15=(a15*a19);
  a15=(a15*a04);
  a20=(a07*a01);
  a18=sin(a18);
  a20=(a20*a18);
  a20=(a20*a03);
  a15=(a15+a20);
  a08=(a08*a15);
  a20=(a09*a02);
  a21=(a00*a01);
  a21=(a21*a04);
  a21=(a21*a18);
  a22=(a07*a01);
  a22=(a22*a19);
  a22=(a22*a03);
  a21=(a21+a22);
  a20=(a20*a21);
  a08=(a08+a20);
  a20=6.6666666666666663e-01;
  a22=(a20*a01);
  a22=(a22*a12);
  a23=(a16*a17);
  a23=(a23*a05);
  a23=(a23*a19);
  a24=(a16*a17);
  a24=(a24*a06);
  a24=(a24*a18);
  a23=(a23+a24);
  a22=(a22*a23);
  a08=(a08+a22);
  if (res[0]!=0) res[0][1]=a08;
  a22=(a13*a11);
  a23=(a07*a01);
  a24=arg[0]? arg[0][2] : 0;
  a25=cos(a24);
  a23=(a23*a25);
  a23=(a23*a04);
  a26=(a07*a01);
  a24=sin(a24);
  a26=(a26*a24);
  a26=(a26*a03);
  a23=(a23+a26);
  a22=(a22*a23);
  a26=(a09*a02);
  a27=(a00*a01);
  a27=(a27*a04);
  a27=(a27*a24);
  a28=(a07*a01);
  a28=(a28*a25);
  a28=(a28*a03);
  a27=(a27+a28);
  a26=(a26*a27);
  a22=(a22+a26);
  a26=(a07*a01);
  a26=(a26*a12);
  a28=(a16*a17);
  a28=(a28*a05);
  a28=(a28*a25);
  a29=(a16*a17);
  a29=(a29*a06);
  a29=(a29*a24);
  a28=(a28+a29);
  a26=(a26*a28);
  a22=(a22+a26);
  if (res[0]!=0) res[0][2]=a22;
  a26=arg[2]? arg[2][13] : 0;
  a28=arg[2]? arg[2][6] : 0;
  a29=(a10*a28);
  a26=(a26-a29);
  a29=(a26*a02);
  a30=arg[2]? arg[2][11] : 0;
  a31=arg[2]? arg[2][7] : 0;
  a32=(a10*a31);
  a33=(a30+a32);
  a34=arg[2]? arg[2][15] : 0;
  a35=(a13*a34);
  a33=(a33+a35);
  a35=(a11*a33);
  a35=(a29+a35);
  if (res[0]!=0) res[0][3]=a35;
  if (res[0]!=0) res[0][4]=a08;
  a08=casadi_sq(a21);
  a08=(a08*a09);
  a35=casadi_sq(a15);
  a35=(a35*a13);
  a08=(a08+a35);
  a20=(a20*a01);
  a20=(a20*a12);
  a35=(a16*a17);
  a20=(a20*a35);
  a08=(a08+a20);
  if (res[0]!=0) res[0][5]=a08;
  a08=(a13*a15);
  a08=(a08*a23);
  a20=(a09*a21);
  a20=(a20*a27);
  a08=(a08+a20);
  a20=(a07*a01);
  a20=(a20*a12);
  a35=(a16*a17);
  a35=(a35*a19);
  a35=(a35*a25);
  a36=(a16*a17);
  a36=(a36*a18);
  a36=(a36*a24);
  a35=(a35+a36);
  a20=(a20*a35);
  a08=(a08+a20);
  if (res[0]!=0) res[0][6]=a08;
  a20=(a26*a21);
  a35=(a15*a33);
  a35=(a20+a35);
  if (res[0]!=0) res[0][7]=a35;
  if (res[0]!=0) res[0][8]=a22;
  if (res[0]!=0) res[0][9]=a08;
  a08=casadi_sq(a27);
  a08=(a08*a09);
  a22=casadi_sq(a23);
  a22=(a22*a13);
  a08=(a08+a22);
  a22=(a07*a01);
  a22=(a22*a12);
  a35=(a16*a17);
  a22=(a22*a35);
  a08=(a08+a22);
  if (res[0]!=0) res[0][10]=a08;
  a08=(a26*a27);
  a22=(a23*a33);
  a22=(a08+a22);
  if (res[0]!=0) res[0][11]=a22;
  a30=(a30+a32);
  a32=(a30*a11);
  a32=(a32+a29);
  a29=(a13*a34);
  a29=(a29*a11);
  a32=(a32+a29);
  if (res[0]!=0) res[0][12]=a32;
  a32=(a30*a15);
  a32=(a32+a20);
  a20=(a13*a34);
  a20=(a20*a15);
  a32=(a32+a20);
  if (res[0]!=0) res[0][13]=a32;
  a32=(a30*a23);
  a32=(a32+a08);
  a08=(a13*a34);
  a08=(a08*a23);
  a32=(a32+a08);
  if (res[0]!=0) res[0][14]=a32;
  a32=arg[2]? arg[2][5] : 0;
  a08=arg[2]? arg[2][14] : 0;
  a32=(a32+a08);
  a08=(a30*a34);
  a32=(a32+a08);
  a33=(a34*a33);
  a32=(a32+a33);
  if (res[0]!=0) res[0][15]=a32;
  a32=arg[0]? arg[0][4] : 0;
  a33=(a00*a01);
  a33=(a33*a05);
  a33=(a33*a04);
  a08=(a00*a01);
  a08=(a08*a06);
  a08=(a08*a03);
  a33=(a33+a08);
  a33=(a32*a33);
  a08=arg[0]? arg[0][7] : 0;
  a20=(a08*a11);
  a33=(a33+a20);
  a20=(a08*a26);
  a29=(a00*a01);
  a29=(a29*a32);
  a29=(a29*a06);
  a22=(a34*a08);
  a22=(a22*a03);
  a22=(a29-a22);
  a35=(a00*a01);
  a36=arg[0]? arg[0][5] : 0;
  a35=(a35*a36);
  a35=(a35*a18);
  a22=(a22+a35);
  a37=(a00*a01);
  a38=arg[0]? arg[0][6] : 0;
  a37=(a37*a38);
  a37=(a37*a24);
  a22=(a22+a37);
  a39=(a22*a04);
  a40=arg[2]? arg[2][29] : 0;
  a41=(a34*a08);
  a41=(a41*a04);
  a41=(a40+a41);
  a42=(a07*a01);
  a42=(a42*a32);
  a42=(a42*a05);
  a41=(a41+a42);
  a43=(a07*a01);
  a43=(a43*a36);
  a43=(a43*a19);
  a41=(a41+a43);
  a44=(a07*a01);
  a44=(a44*a38);
  a44=(a44*a25);
  a41=(a41+a44);
  a45=(a41*a03);
  a39=(a39+a45);
  a45=(a09*a39);
  a20=(a20+a45);
  a33=(a33*a20);
  a45=(a32*a02);
  a46=(a00*a01);
  a46=(a46*a05);
  a46=(a46*a03);
  a47=(a07*a01);
  a47=(a47*a04);
  a47=(a47*a06);
  a46=(a46+a47);
  a46=(a08*a46);
  a45=(a45+a46);
  a46=(a08*a30);
  a47=(a41*a04);
  a48=(a22*a03);
  a49=(a47-a48);
  a50=(a13*a49);
  a46=(a46+a50);
  a45=(a45*a46);
  a33=(a33+a45);
  a45=(a00*a01);
  a45=(a45*a32);
  a45=(a45*a04);
  a45=(a45*a06);
  a50=(a07*a01);
  a50=(a50*a32);
  a50=(a50*a05);
  a50=(a50*a03);
  a45=(a45+a50);
  a50=(a46*a45);
  a33=(a33-a50);
  a50=(a00*a01);
  a50=(a50*a32);
  a50=(a50*a05);
  a50=(a50*a04);
  a51=(a00*a01);
  a51=(a51*a32);
  a51=(a51*a06);
  a51=(a51*a03);
  a50=(a50+a51);
  a51=(a20*a50);
  a33=(a33-a51);
  a11=(a13*a11);
  a51=arg[2]? arg[2][30] : 0;
  a52=(a51*a04);
  a45=(a32*a45);
  a52=(a52+a45);
  a45=(a00*a01);
  a45=(a45*a36);
  a45=(a45*a04);
  a45=(a45*a18);
  a53=(a07*a01);
  a53=(a53*a36);
  a53=(a53*a19);
  a53=(a53*a03);
  a45=(a45+a53);
  a53=(a36*a45);
  a52=(a52+a53);
  a53=(a00*a01);
  a53=(a53*a38);
  a53=(a53*a04);
  a53=(a53*a24);
  a54=(a07*a01);
  a54=(a54*a38);
  a54=(a54*a25);
  a54=(a54*a03);
  a53=(a53+a54);
  a54=(a38*a53);
  a52=(a52+a54);
  a22=(a22*a04);
  a41=(a41*a03);
  a22=(a22+a41);
  a41=(a08*a22);
  a52=(a52-a41);
  a11=(a11*a52);
  a33=(a33+a11);
  a02=(a09*a02);
  a11=(a51*a03);
  a50=(a32*a50);
  a11=(a11+a50);
  a50=(a00*a01);
  a50=(a50*a36);
  a50=(a50*a19);
  a50=(a50*a04);
  a41=(a00*a01);
  a41=(a41*a36);
  a41=(a41*a18);
  a41=(a41*a03);
  a50=(a50+a41);
  a41=(a36*a50);
  a11=(a11+a41);
  a41=(a00*a01);
  a41=(a41*a38);
  a41=(a41*a25);
  a41=(a41*a04);
  a54=(a00*a01);
  a54=(a54*a38);
  a54=(a54*a24);
  a54=(a54*a03);
  a41=(a41+a54);
  a54=(a38*a41);
  a11=(a11+a54);
  a47=(a47-a48);
  a48=(a34*a08);
  a54=casadi_sq(a04);
  a48=(a48*a54);
  a47=(a47-a48);
  a48=(a34*a08);
  a54=casadi_sq(a03);
  a48=(a48*a54);
  a47=(a47-a48);
  a48=(a08*a47);
  a11=(a11+a48);
  a02=(a02*a11);
  a33=(a33+a02);
  a02=(a07*a01);
  a02=(a02*a12);
  a48=(a00*a01);
  a54=(a00*a01);
  a55=casadi_sq(a32);
  a54=(a54*a55);
  a54=(a54*a05);
  a56=(a00*a01);
  a57=casadi_sq(a36);
  a56=(a56*a57);
  a56=(a56*a19);
  a58=(a54+a56);
  a48=(a48*a58);
  a48=(a48*a06);
  a59=(a07*a01);
  a60=(a00*a01);
  a60=(a60*a55);
  a60=(a60*a06);
  a61=(a51+a60);
  a62=(a00*a01);
  a62=(a62*a57);
  a62=(a62*a18);
  a61=(a61+a62);
  a59=(a59*a61);
  a59=(a59*a05);
  a48=(a48+a59);
  a02=(a02*a48);
  a33=(a33+a02);
  a02=(a07*a01);
  a02=(a02*a12);
  a48=(a00*a01);
  a54=(a54+a56);
  a56=(a00*a01);
  a59=casadi_sq(a38);
  a56=(a56*a59);
  a56=(a56*a25);
  a54=(a54+a56);
  a48=(a48*a54);
  a48=(a48*a06);
  a56=(a07*a01);
  a57=(a51+a60);
  a57=(a57+a62);
  a62=(a00*a01);
  a62=(a62*a59);
  a62=(a62*a24);
  a57=(a57+a62);
  a56=(a56*a57);
  a56=(a56*a05);
  a48=(a48+a56);
  a02=(a02*a48);
  a33=(a33+a02);
  a02=(a07*a01);
  a02=(a02*a12);
  a48=(a07*a01);
  a51=(a51+a60);
  a48=(a48*a51);
  a48=(a48*a05);
  a51=(a16*a17);
  a51=(a51*a55);
  a51=(a51*a05);
  a51=(a51*a06);
  a48=(a48+a51);
  a02=(a02*a48);
  a33=(a33+a02);
  if (res[1]!=0) res[1][0]=a33;
  a33=(a00*a01);
  a33=(a33*a19);
  a33=(a33*a04);
  a02=(a00*a01);
  a02=(a02*a18);
  a02=(a02*a03);
  a33=(a33+a02);
  a33=(a36*a33);
  a02=(a08*a15);
  a33=(a33+a02);
  a33=(a33*a20);
  a36=(a36*a21);
  a02=(a00*a01);
  a02=(a02*a19);
  a02=(a02*a03);
  a48=(a07*a01);
  a48=(a48*a04);
  a48=(a48*a18);
  a02=(a02+a48);
  a02=(a08*a02);
  a36=(a36+a02);
  a36=(a36*a46);
  a33=(a33+a36);
  a45=(a46*a45);
  a33=(a33-a45);
  a50=(a20*a50);
  a33=(a33-a50);
  a15=(a13*a15);
  a15=(a15*a52);
  a33=(a33+a15);
  a21=(a09*a21);
  a21=(a21*a11);
  a33=(a33+a21);
  a21=(a07*a01);
  a21=(a21*a12);
  a15=(a00*a01);
  a15=(a15*a58);
  a15=(a15*a18);
  a58=(a07*a01);
  a58=(a58*a61);
  a58=(a58*a19);
  a15=(a15+a58);
  a21=(a21*a15);
  a33=(a33+a21);
  a21=(a07*a01);
  a21=(a21*a12);
  a15=(a00*a01);
  a15=(a15*a54);
  a15=(a15*a18);
  a58=(a07*a01);
  a58=(a58*a57);
  a58=(a58*a19);
  a15=(a15+a58);
  a21=(a21*a15);
  a33=(a33+a21);
  if (res[1]!=0) res[1][1]=a33;
  a33=(a00*a01);
  a33=(a33*a25);
  a33=(a33*a04);
  a21=(a00*a01);
  a21=(a21*a24);
  a21=(a21*a03);
  a33=(a33+a21);
  a33=(a38*a33);
  a21=(a08*a23);
  a33=(a33+a21);
  a33=(a33*a20);
  a38=(a38*a27);
  a21=(a00*a01);
  a21=(a21*a25);
  a21=(a21*a03);
  a15=(a07*a01);
  a15=(a15*a04);
  a15=(a15*a24);
  a21=(a21+a15);
  a21=(a08*a21);
  a38=(a38+a21);
  a38=(a38*a46);
  a33=(a33+a38);
  a53=(a46*a53);
  a33=(a33-a53);
  a41=(a20*a41);
  a33=(a33-a41);
  a23=(a13*a23);
  a23=(a23*a52);
  a33=(a33+a23);
  a09=(a09*a27);
  a09=(a09*a11);
  a33=(a33+a09);
  a09=(a07*a01);
  a09=(a09*a12);
  a12=(a00*a01);
  a12=(a12*a54);
  a12=(a12*a24);
  a54=(a07*a01);
  a54=(a54*a57);
  a54=(a54*a25);
  a12=(a12+a54);
  a09=(a09*a12);
  a33=(a33+a09);
  if (res[1]!=0) res[1][2]=a33;
  a30=(a30*a52);
  a26=(a26*a11);
  a30=(a30+a26);
  a46=(a46*a22);
  a30=(a30+a46);
  a20=(a20*a47);
  a30=(a30-a20);
  a13=(a13*a34);
  a13=(a13*a52);
  a30=(a30+a13);
  if (res[1]!=0) res[1][3]=a30;
  a30=(a00*a17);
  a13=arg[2]? arg[2][28] : 0;
  a14=(a13*a14);
  a52=arg[2]? arg[2][3] : 0;
  a14=(a14-a52);
  a30=(a30*a14);
  a30=(a30*a06);
  a52=arg[2]? arg[2][9] : 0;
  a20=(a07*a52);
  a20=(a20*a01);
  a20=(a20*a06);
  a30=(a30+a20);
  a20=(a00*a01);
  a20=(a20*a13);
  a20=(a20*a10);
  a20=(a20*a06);
  a30=(a30+a20);
  if (res[2]!=0) res[2][0]=a30;
  a30=-2.2222222222222221e-01;
  a30=(a30*a17);
  a30=(a30*a14);
  a30=(a30*a18);
  a20=(a07*a52);
  a20=(a20*a01);
  a20=(a20*a18);
  a30=(a30+a20);
  a20=(a00*a01);
  a20=(a20*a13);
  a20=(a20*a10);
  a20=(a20*a18);
  a30=(a30+a20);
  if (res[2]!=0) res[2][1]=a30;
  a30=-1.1111111111111110e-01;
  a20=(a30*a17);
  a20=(a20*a14);
  a20=(a20*a24);
  a14=(a07*a52);
  a14=(a14*a01);
  a14=(a14*a24);
  a20=(a20+a14);
  a14=(a00*a01);
  a14=(a14*a13);
  a14=(a14*a10);
  a14=(a14*a24);
  a20=(a20+a14);
  if (res[2]!=0) res[2][2]=a20;
  a20=(a34*a03);
  a14=arg[2]? arg[2][8] : 0;
  a14=(a14*a04);
  a14=(a20+a14);
  a52=(a52*a14);
  a13=(a13*a10);
  a28=(a28*a04);
  a20=(a20+a28);
  a31=(a31*a03);
  a20=(a20+a31);
  a13=(a13*a20);
  a52=(a52-a13);
  if (res[2]!=0) res[2][3]=a52;
  a52=(a00*a01);
  a13=arg[2]? arg[2][20] : 0;
  a20=arg[2]? arg[2][19] : 0;
  a31=arg[2]? arg[2][22] : 0;
  a28=arg[1]? arg[1][0] : 0;
  a31=(a31+a28);
  a28=(a39/a49);
  a28=atan(a28);
  a31=(a31+a28);
  a10=casadi_sq(a31);
  a20=(a20*a10);
  a13=(a13+a20);
  a20=casadi_sq(a39);
  a10=casadi_sq(a49);
  a10=(a20+a10);
  a14=(a13*a10);
  a47=1.;
  a46=casadi_sq(a49);
  a20=(a20/a46);
  a20=(a47+a20);
  a20=sqrt(a20);
  a46=(a03/a20);
  a22=(1./a20);
  a26=(a22/a49);
  a26=(a26*a39);
  a26=(a26*a04);
  a46=(a46-a26);
  a14=(a14*a46);
  a46=arg[2]? arg[2][21] : 0;
  a26=(a46*a10);
  a11=(a04/a20);
  a33=(a22/a49);
  a33=(a33*a39);
  a33=(a33*a03);
  a11=(a11+a33);
  a26=(a26*a11);
  a26=(a26*a31);
  a14=(a14-a26);
  a52=(a52*a14);
  a52=(a52*a06);
  a26=(a00*a01);
  a33=arg[2]? arg[2][24] : 0;
  a09=arg[2]? arg[2][23] : 0;
  a12=arg[1]? arg[1][1] : 0;
  a54=arg[2]? arg[2][16] : 0;
  a57=(a54*a04);
  a27=(a34*a03);
  a57=(a57-a27);
  a23=(a08*a57);
  a23=(a23+a29);
  a23=(a23+a35);
  a23=(a23+a37);
  a41=(a23*a04);
  a54=(a54*a03);
  a53=(a34*a04);
  a54=(a54+a53);
  a08=(a08*a54);
  a08=(a40+a08);
  a08=(a08+a42);
  a08=(a08+a43);
  a08=(a08+a44);
  a38=(a08*a03);
  a41=(a41+a38);
  a08=(a08*a04);
  a23=(a23*a03);
  a08=(a08-a23);
  a23=(a41/a08);
  a23=atan(a23);
  a12=(a12+a23);
  a23=casadi_sq(a12);
  a09=(a09*a23);
  a33=(a33+a09);
  a09=casadi_sq(a41);
  a23=casadi_sq(a08);
  a23=(a09+a23);
  a38=(a33*a23);
  a21=casadi_sq(a08);
  a09=(a09/a21);
  a09=(a47+a09);
  a09=sqrt(a09);
  a21=(a03/a09);
  a15=(1./a09);
  a58=(a15/a08);
  a58=(a58*a41);
  a58=(a58*a04);
  a21=(a21-a58);
  a38=(a38*a21);
  a21=arg[2]? arg[2][25] : 0;
  a58=(a21*a12);
  a58=(a58*a23);
  a61=(a04/a09);
  a50=(a15/a08);
  a50=(a50*a41);
  a50=(a50*a03);
  a61=(a61+a50);
  a58=(a58*a61);
  a38=(a38-a58);
  a26=(a26*a38);
  a26=(a26*a06);
  a52=(a52+a26);
  a26=(a07*a01);
  a46=(a46*a10);
  a22=(a22/a49);
  a22=(a22*a39);
  a22=(a22*a04);
  a20=(a03/a20);
  a22=(a22-a20);
  a46=(a46*a22);
  a46=(a46*a31);
  a13=(a13*a10);
  a13=(a13*a11);
  a46=(a46-a13);
  a26=(a26*a46);
  a26=(a26*a05);
  a52=(a52+a26);
  a26=(a07*a01);
  a21=(a21*a12);
  a21=(a21*a23);
  a15=(a15/a08);
  a15=(a15*a41);
  a15=(a15*a04);
  a09=(a03/a09);
  a15=(a15-a09);
  a21=(a21*a15);
  a33=(a33*a23);
  a33=(a33*a61);
  a21=(a21-a33);
  a26=(a26*a21);
  a26=(a26*a05);
  a52=(a52+a26);
  a26=(a30*a17);
  a33=arg[2]? arg[2][18] : 0;
  a61=arg[2]? arg[2][17] : 0;
  a23=(a40+a42);
  a15=(a23*a06);
  a09=(a00*a01);
  a09=(a09*a32);
  a09=(a09*a05);
  a09=(a09*a06);
  a15=(a15+a09);
  a23=(a23*a05);
  a09=(a07*a01);
  a09=(a09*a32);
  a32=casadi_sq(a06);
  a09=(a09*a32);
  a23=(a23+a09);
  a09=(a15/a23);
  a09=atan(a09);
  a09=casadi_sq(a09);
  a09=(a61*a09);
  a09=(a33+a09);
  a26=(a26*a09);
  a32=casadi_sq(a23);
  a41=casadi_sq(a15);
  a32=(a32+a41);
  a26=(a26*a32);
  a08=casadi_sq(a23);
  a41=(a41/a08);
  a41=(a47+a41);
  a41=sqrt(a41);
  a08=(a06/a41);
  a12=(1./a41);
  a13=(a12/a23);
  a13=(a13*a15);
  a13=(a13*a05);
  a08=(a08-a13);
  a26=(a26*a08);
  a26=(a26*a06);
  a52=(a52+a26);
  a26=(a30*a17);
  a08=(a29+a35);
  a13=(a08*a19);
  a31=(a40+a42);
  a31=(a31+a43);
  a20=(a31*a18);
  a13=(a13+a20);
  a31=(a31*a19);
  a08=(a08*a18);
  a31=(a31-a08);
  a08=(a13/a31);
  a08=atan(a08);
  a08=casadi_sq(a08);
  a08=(a61*a08);
  a08=(a33+a08);
  a26=(a26*a08);
  a20=casadi_sq(a13);
  a39=casadi_sq(a31);
  a39=(a20+a39);
  a26=(a26*a39);
  a49=casadi_sq(a31);
  a20=(a20/a49);
  a20=(a47+a20);
  a20=sqrt(a20);
  a49=(a18/a20);
  a58=(1./a20);
  a50=(a58/a31);
  a50=(a50*a13);
  a50=(a50*a19);
  a49=(a49-a50);
  a26=(a26*a49);
  a26=(a26*a06);
  a52=(a52+a26);
  a26=(a30*a17);
  a29=(a29+a35);
  a29=(a29+a37);
  a37=(a29*a25);
  a40=(a40+a42);
  a40=(a40+a43);
  a40=(a40+a44);
  a44=(a40*a24);
  a37=(a37+a44);
  a40=(a40*a25);
  a29=(a29*a24);
  a40=(a40-a29);
  a29=(a37/a40);
  a29=atan(a29);
  a29=casadi_sq(a29);
  a61=(a61*a29);
  a33=(a33+a61);
  a26=(a26*a33);
  a61=casadi_sq(a37);
  a29=casadi_sq(a40);
  a29=(a61+a29);
  a26=(a26*a29);
  a44=casadi_sq(a40);
  a61=(a61/a44);
  a47=(a47+a61);
  a47=sqrt(a47);
  a61=(a24/a47);
  a44=(1./a47);
  a43=(a44/a40);
  a43=(a43*a37);
  a43=(a43*a25);
  a61=(a61-a43);
  a26=(a26*a61);
  a26=(a26*a06);
  a52=(a52+a26);
  a26=(a16*a17);
  a26=(a26*a09);
  a26=(a26*a32);
  a41=(a05/a41);
  a12=(a12/a23);
  a12=(a12*a15);
  a12=(a12*a06);
  a41=(a41+a12);
  a26=(a26*a41);
  a26=(a26*a05);
  a52=(a52-a26);
  a26=(a16*a17);
  a26=(a26*a08);
  a26=(a26*a39);
  a20=(a19/a20);
  a58=(a58/a31);
  a58=(a58*a13);
  a58=(a58*a18);
  a20=(a20+a58);
  a26=(a26*a20);
  a26=(a26*a05);
  a52=(a52-a26);
  a26=(a16*a17);
  a26=(a26*a33);
  a26=(a26*a29);
  a47=(a25/a47);
  a44=(a44/a40);
  a44=(a44*a37);
  a44=(a44*a24);
  a47=(a47+a44);
  a26=(a26*a47);
  a26=(a26*a05);
  a52=(a52-a26);
  a26=arg[2]? arg[2][26] : 0;
  a44=(a00*a26);
  a44=(a44*a01);
  a44=(a44*a10);
  a44=(a44*a11);
  a44=(a44*a28);
  a44=(a44*a06);
  a52=(a52-a44);
  a44=(a07*a26);
  a44=(a44*a01);
  a44=(a44*a10);
  a44=(a44*a22);
  a44=(a44*a28);
  a44=(a44*a05);
  a52=(a52+a44);
  if (res[3]!=0) res[3][0]=a52;
  a52=(a00*a01);
  a52=(a52*a14);
  a52=(a52*a18);
  a44=(a00*a01);
  a44=(a44*a38);
  a44=(a44*a18);
  a52=(a52+a44);
  a44=(a07*a01);
  a44=(a44*a46);
  a44=(a44*a19);
  a52=(a52+a44);
  a44=(a07*a01);
  a44=(a44*a21);
  a44=(a44*a19);
  a52=(a52+a44);
  a44=(a30*a17);
  a44=(a44*a08);
  a44=(a44*a39);
  a44=(a44*a49);
  a44=(a44*a18);
  a52=(a52+a44);
  a44=(a30*a17);
  a44=(a44*a33);
  a44=(a44*a29);
  a44=(a44*a61);
  a44=(a44*a18);
  a52=(a52+a44);
  a44=(a16*a17);
  a44=(a44*a08);
  a44=(a44*a39);
  a44=(a44*a20);
  a44=(a44*a19);
  a52=(a52-a44);
  a44=(a16*a17);
  a44=(a44*a33);
  a44=(a44*a29);
  a44=(a44*a47);
  a44=(a44*a19);
  a52=(a52-a44);
  a44=(a00*a26);
  a44=(a44*a01);
  a44=(a44*a10);
  a44=(a44*a11);
  a44=(a44*a28);
  a44=(a44*a18);
  a52=(a52-a44);
  a44=(a07*a26);
  a44=(a44*a01);
  a44=(a44*a10);
  a44=(a44*a22);
  a44=(a44*a28);
  a44=(a44*a19);
  a52=(a52+a44);
  if (res[3]!=0) res[3][1]=a52;
  a52=(a00*a01);
  a52=(a52*a14);
  a52=(a52*a24);
  a44=(a00*a01);
  a44=(a44*a38);
  a44=(a44*a24);
  a52=(a52+a44);
  a44=(a07*a01);
  a44=(a44*a46);
  a44=(a44*a25);
  a52=(a52+a44);
  a44=(a07*a01);
  a44=(a44*a21);
  a44=(a44*a25);
  a52=(a52+a44);
  a30=(a30*a17);
  a30=(a30*a33);
  a30=(a30*a29);
  a30=(a30*a61);
  a30=(a30*a24);
  a52=(a52+a30);
  a16=(a16*a17);
  a16=(a16*a33);
  a16=(a16*a29);
  a16=(a16*a47);
  a16=(a16*a25);
  a52=(a52-a16);
  a00=(a00*a26);
  a00=(a00*a01);
  a00=(a00*a10);
  a00=(a00*a11);
  a00=(a00*a28);
  a00=(a00*a24);
  a52=(a52-a00);
  a07=(a07*a26);
  a07=(a07*a01);
  a07=(a07*a10);
  a07=(a07*a22);
  a07=(a07*a28);
  a07=(a07*a25);
  a52=(a52+a07);
  if (res[3]!=0) res[3][2]=a52;
  a57=(a57*a38);
  a54=(a54*a21);
  a57=(a57+a54);
  a46=(a34*a46);
  a46=(a46*a04);
  a57=(a57+a46);
  a34=(a34*a14);
  a34=(a34*a03);
  a57=(a57-a34);
  a34=(a26*a10);
  a14=arg[2]? arg[2][27] : 0;
  a03=(a14*a03);
  a53=(a53-a03);
  a34=(a34*a53);
  a34=(a34*a22);
  a34=(a34*a28);
  a57=(a57+a34);
  a26=(a26*a10);
  a14=(a14*a04);
  a14=(a14+a27);
  a26=(a26*a14);
  a26=(a26*a11);
  a26=(a26*a28);
  a57=(a57+a26);
  if (res[3]!=0) res[3][3]=a57;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_eom(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_eom_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_eom_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_eom_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_eom_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_eom_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_eom_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_eom_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_eom_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_eom_name_out(casadi_int i) {
  switch (i) {
    case 0: return "E";
    case 1: return "F";
    case 2: return "tau_bg";
    case 3: return "tau_h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_eom_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_eom_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s4;
    case 2: return casadi_s4;
    case 3: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_eom_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_eom_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n3_output:(x[8],p[31])->(y[2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[1]? arg[1][15] : 0;
  a1=arg[0]? arg[0][3] : 0;
  a2=cos(a1);
  a0=(a0*a2);
  a2=3.3333333333333331e-01;
  a3=arg[1]? arg[1][0] : 0;
  a4=(a2*a3);
  a5=arg[0]? arg[0][0] : 0;
  a5=cos(a5);
  a4=(a4*a5);
  a0=(a0+a4);
  a4=(a2*a3);
  a5=arg[0]? arg[0][1] : 0;
  a5=cos(a5);
  a4=(a4*a5);
  a0=(a0+a4);
  a2=(a2*a3);
  a3=arg[0]? arg[0][2] : 0;
  a3=cos(a3);
  a2=(a2*a3);
  a0=(a0+a2);
  if (res[0]!=0) res[0][0]=a0;
  if (res[0]!=0) res[0][1]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_output(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_output_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_output_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_output_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_output_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_output_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_output_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_output_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_output_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_output_name_out(casadi_int i) {
  switch (i) {
    case 0: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_output_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_output_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_output_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_output_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n3_lie:(x[8],u[2],p[31])->(H[2],G[2],phi[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69;
  a00=-3.3333333333333331e-01;
  a01=arg[2]? arg[2][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][4] : 0;
  a02=(a02*a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a04);
  a02=(a02*a05);
  a02=(a02*a03);
  a06=(a00*a01);
  a07=arg[0]? arg[0][5] : 0;
  a06=(a06*a07);
  a08=arg[0]? arg[0][1] : 0;
  a09=cos(a08);
  a06=(a06*a09);
  a06=(a06*a07);
  a02=(a02+a06);
  a06=(a00*a01);
  a10=arg[0]? arg[0][6] : 0;
  a06=(a06*a10);
  a11=arg[0]? arg[0][2] : 0;
  a12=cos(a11);
  a06=(a06*a12);
  a06=(a06*a10);
  a02=(a02+a06);
  a06=arg[2]? arg[2][15] : 0;
  a13=arg[0]? arg[0][7] : 0;
  a14=(a06*a13);
  a15=arg[0]? arg[0][3] : 0;
  a16=cos(a15);
  a14=(a14*a16);
  a14=(a14*a13);
  a02=(a02-a14);
  a14=(a00*a01);
  a04=sin(a04);
  a14=(a14*a04);
  a17=casadi_sq(a01);
  a18=(a00*a17);
  a19=arg[2]? arg[2][28] : 0;
  a20=arg[2]? arg[2][1] : 0;
  a21=(a19*a20);
  a22=arg[2]? arg[2][3] : 0;
  a21=(a21-a22);
  a18=(a18*a21);
  a18=(a18*a04);
  a22=3.3333333333333331e-01;
  a23=arg[2]? arg[2][9] : 0;
  a24=(a22*a23);
  a24=(a24*a01);
  a24=(a24*a04);
  a18=(a18+a24);
  a24=(a00*a01);
  a24=(a24*a19);
  a25=arg[2]? arg[2][4] : 0;
  a24=(a24*a25);
  a24=(a24*a04);
  a18=(a18+a24);
  a24=(a00*a01);
  a24=(a24*a05);
  a24=(a24*a16);
  a26=(a00*a01);
  a26=(a26*a04);
  a15=sin(a15);
  a26=(a26*a15);
  a24=(a24+a26);
  a24=(a03*a24);
  a26=(a22*a01);
  a26=(a26*a05);
  a26=(a26*a16);
  a27=(a22*a01);
  a27=(a27*a04);
  a27=(a27*a15);
  a26=(a26+a27);
  a27=(a13*a26);
  a24=(a24+a27);
  a27=arg[2]? arg[2][13] : 0;
  a28=arg[2]? arg[2][6] : 0;
  a29=(a25*a28);
  a27=(a27-a29);
  a29=(a13*a27);
  a30=arg[2]? arg[2][12] : 0;
  a30=(a30+a25);
  a31=(a00*a01);
  a31=(a31*a03);
  a31=(a31*a04);
  a32=(a06*a13);
  a32=(a32*a15);
  a32=(a31-a32);
  a33=(a00*a01);
  a33=(a33*a07);
  a08=sin(a08);
  a33=(a33*a08);
  a32=(a32+a33);
  a34=(a00*a01);
  a34=(a34*a10);
  a11=sin(a11);
  a34=(a34*a11);
  a32=(a32+a34);
  a35=(a32*a16);
  a36=arg[2]? arg[2][29] : 0;
  a37=(a06*a13);
  a37=(a37*a16);
  a37=(a36+a37);
  a38=(a22*a01);
  a38=(a38*a03);
  a38=(a38*a05);
  a37=(a37+a38);
  a39=(a22*a01);
  a39=(a39*a07);
  a39=(a39*a09);
  a37=(a37+a39);
  a40=(a22*a01);
  a40=(a40*a10);
  a40=(a40*a12);
  a37=(a37+a40);
  a41=(a37*a15);
  a35=(a35+a41);
  a41=(a30*a35);
  a29=(a29+a41);
  a24=(a24*a29);
  a41=(a00*a01);
  a41=(a41*a16);
  a41=(a41*a04);
  a42=(a22*a01);
  a42=(a42*a05);
  a42=(a42*a15);
  a41=(a41+a42);
  a42=(a03*a41);
  a43=(a00*a01);
  a43=(a43*a05);
  a43=(a43*a15);
  a44=(a22*a01);
  a44=(a44*a16);
  a44=(a44*a04);
  a43=(a43+a44);
  a43=(a13*a43);
  a42=(a42+a43);
  a43=arg[2]? arg[2][11] : 0;
  a44=arg[2]? arg[2][7] : 0;
  a45=(a25*a44);
  a46=(a43+a45);
  a47=(a13*a46);
  a48=arg[2]? arg[2][10] : 0;
  a48=(a48+a25);
  a49=(a37*a16);
  a50=(a32*a15);
  a51=(a49-a50);
  a52=(a48*a51);
  a47=(a47+a52);
  a42=(a42*a47);
  a24=(a24+a42);
  a42=(a00*a01);
  a42=(a42*a03);
  a42=(a42*a16);
  a42=(a42*a04);
  a52=(a22*a01);
  a52=(a52*a03);
  a52=(a52*a05);
  a52=(a52*a15);
  a42=(a42+a52);
  a52=(a47*a42);
  a24=(a24-a52);
  a52=(a00*a01);
  a52=(a52*a03);
  a52=(a52*a05);
  a52=(a52*a16);
  a53=(a00*a01);
  a53=(a53*a03);
  a53=(a53*a04);
  a53=(a53*a15);
  a52=(a52+a53);
  a53=(a29*a52);
  a24=(a24-a53);
  a53=(a48*a26);
  a54=arg[2]? arg[2][30] : 0;
  a55=(a54*a16);
  a42=(a03*a42);
  a55=(a55+a42);
  a42=(a00*a01);
  a42=(a42*a07);
  a42=(a42*a16);
  a42=(a42*a08);
  a56=(a22*a01);
  a56=(a56*a07);
  a56=(a56*a09);
  a56=(a56*a15);
  a42=(a42+a56);
  a56=(a07*a42);
  a55=(a55+a56);
  a56=(a00*a01);
  a56=(a56*a10);
  a56=(a56*a16);
  a56=(a56*a11);
  a57=(a22*a01);
  a57=(a57*a10);
  a57=(a57*a12);
  a57=(a57*a15);
  a56=(a56+a57);
  a57=(a10*a56);
  a55=(a55+a57);
  a32=(a32*a16);
  a37=(a37*a15);
  a32=(a32+a37);
  a37=(a13*a32);
  a55=(a55-a37);
  a53=(a53*a55);
  a24=(a24+a53);
  a53=(a30*a41);
  a37=(a54*a15);
  a52=(a03*a52);
  a37=(a37+a52);
  a52=(a00*a01);
  a52=(a52*a07);
  a52=(a52*a09);
  a52=(a52*a16);
  a57=(a00*a01);
  a57=(a57*a07);
  a57=(a57*a08);
  a57=(a57*a15);
  a52=(a52+a57);
  a57=(a07*a52);
  a37=(a37+a57);
  a57=(a00*a01);
  a57=(a57*a10);
  a57=(a57*a12);
  a57=(a57*a16);
  a58=(a00*a01);
  a58=(a58*a10);
  a58=(a58*a11);
  a58=(a58*a15);
  a57=(a57+a58);
  a58=(a10*a57);
  a37=(a37+a58);
  a49=(a49-a50);
  a50=(a06*a13);
  a58=casadi_sq(a16);
  a50=(a50*a58);
  a49=(a49-a50);
  a50=(a06*a13);
  a58=casadi_sq(a15);
  a50=(a50*a58);
  a49=(a49-a50);
  a50=(a13*a49);
  a37=(a37+a50);
  a53=(a53*a37);
  a24=(a24+a53);
  a53=(a22*a01);
  a50=arg[2]? arg[2][2] : 0;
  a50=(a50+a20);
  a53=(a53*a50);
  a20=(a00*a01);
  a58=(a00*a01);
  a59=casadi_sq(a03);
  a58=(a58*a59);
  a58=(a58*a05);
  a60=(a00*a01);
  a61=casadi_sq(a07);
  a60=(a60*a61);
  a60=(a60*a09);
  a62=(a58+a60);
  a20=(a20*a62);
  a20=(a20*a04);
  a63=(a22*a01);
  a64=(a00*a01);
  a64=(a64*a59);
  a64=(a64*a04);
  a65=(a54+a64);
  a66=(a00*a01);
  a66=(a66*a61);
  a66=(a66*a08);
  a65=(a65+a66);
  a63=(a63*a65);
  a63=(a63*a05);
  a20=(a20+a63);
  a53=(a53*a20);
  a24=(a24+a53);
  a53=(a22*a01);
  a53=(a53*a50);
  a20=(a00*a01);
  a58=(a58+a60);
  a60=(a00*a01);
  a63=casadi_sq(a10);
  a60=(a60*a63);
  a60=(a60*a12);
  a58=(a58+a60);
  a20=(a20*a58);
  a20=(a20*a04);
  a60=(a22*a01);
  a61=(a54+a64);
  a61=(a61+a66);
  a66=(a00*a01);
  a66=(a66*a63);
  a66=(a66*a11);
  a61=(a61+a66);
  a60=(a60*a61);
  a60=(a60*a05);
  a20=(a20+a60);
  a53=(a53*a20);
  a24=(a24+a53);
  a53=(a22*a01);
  a53=(a53*a50);
  a20=(a22*a01);
  a54=(a54+a64);
  a20=(a20*a54);
  a20=(a20*a05);
  a54=1.1111111111111110e-01;
  a64=(a54*a17);
  a64=(a64*a59);
  a64=(a64*a05);
  a64=(a64*a04);
  a20=(a20+a64);
  a53=(a53*a20);
  a24=(a24+a53);
  a18=(a18-a24);
  a24=casadi_sq(a41);
  a24=(a24*a30);
  a53=casadi_sq(a26);
  a53=(a53*a48);
  a24=(a24+a53);
  a53=(a01*a50);
  a20=(a54*a17);
  a53=(a53*a20);
  a24=(a24+a53);
  a53=(a18/a24);
  a20=(a48*a26);
  a64=(a22*a01);
  a64=(a64*a09);
  a64=(a64*a16);
  a59=(a22*a01);
  a59=(a59*a08);
  a59=(a59*a15);
  a64=(a64+a59);
  a20=(a20*a64);
  a59=(a30*a41);
  a60=(a00*a01);
  a60=(a60*a16);
  a60=(a60*a08);
  a66=(a22*a01);
  a66=(a66*a09);
  a66=(a66*a15);
  a60=(a60+a66);
  a59=(a59*a60);
  a20=(a20+a59);
  a59=6.6666666666666663e-01;
  a66=(a59*a01);
  a66=(a66*a50);
  a63=(a54*a17);
  a63=(a63*a05);
  a63=(a63*a09);
  a67=(a54*a17);
  a67=(a67*a04);
  a67=(a67*a08);
  a63=(a63+a67);
  a66=(a66*a63);
  a20=(a20+a66);
  a20=(a20/a24);
  a66=-2.2222222222222221e-01;
  a66=(a66*a17);
  a66=(a66*a21);
  a66=(a66*a08);
  a63=(a22*a23);
  a63=(a63*a01);
  a63=(a63*a08);
  a66=(a66+a63);
  a63=(a00*a01);
  a63=(a63*a19);
  a63=(a63*a25);
  a63=(a63*a08);
  a66=(a66+a63);
  a63=(a00*a01);
  a63=(a63*a09);
  a63=(a63*a16);
  a67=(a00*a01);
  a67=(a67*a08);
  a67=(a67*a15);
  a63=(a63+a67);
  a63=(a07*a63);
  a67=(a13*a64);
  a63=(a63+a67);
  a63=(a63*a29);
  a07=(a07*a60);
  a67=(a00*a01);
  a67=(a67*a09);
  a67=(a67*a15);
  a68=(a22*a01);
  a68=(a68*a16);
  a68=(a68*a08);
  a67=(a67+a68);
  a67=(a13*a67);
  a07=(a07+a67);
  a07=(a07*a47);
  a63=(a63+a07);
  a42=(a47*a42);
  a63=(a63-a42);
  a52=(a29*a52);
  a63=(a63-a52);
  a52=(a48*a64);
  a52=(a52*a55);
  a63=(a63+a52);
  a52=(a30*a60);
  a52=(a52*a37);
  a63=(a63+a52);
  a52=(a22*a01);
  a52=(a52*a50);
  a42=(a00*a01);
  a42=(a42*a62);
  a42=(a42*a08);
  a62=(a22*a01);
  a62=(a62*a65);
  a62=(a62*a09);
  a42=(a42+a62);
  a52=(a52*a42);
  a63=(a63+a52);
  a52=(a22*a01);
  a52=(a52*a50);
  a42=(a00*a01);
  a42=(a42*a58);
  a42=(a42*a08);
  a62=(a22*a01);
  a62=(a62*a61);
  a62=(a62*a09);
  a42=(a42+a62);
  a52=(a52*a42);
  a63=(a63+a52);
  a66=(a66-a63);
  a63=(a20*a18);
  a66=(a66-a63);
  a63=casadi_sq(a60);
  a63=(a63*a30);
  a52=casadi_sq(a64);
  a52=(a52*a48);
  a63=(a63+a52);
  a59=(a59*a01);
  a59=(a59*a50);
  a52=(a54*a17);
  a59=(a59*a52);
  a63=(a63+a59);
  a59=casadi_sq(a20);
  a59=(a59*a24);
  a63=(a63-a59);
  a59=(a66/a63);
  a52=(a48*a64);
  a42=(a22*a01);
  a42=(a42*a12);
  a42=(a42*a16);
  a62=(a22*a01);
  a62=(a62*a11);
  a62=(a62*a15);
  a42=(a42+a62);
  a52=(a52*a42);
  a62=(a30*a60);
  a65=(a00*a01);
  a65=(a65*a16);
  a65=(a65*a11);
  a07=(a22*a01);
  a07=(a07*a12);
  a07=(a07*a15);
  a65=(a65+a07);
  a62=(a62*a65);
  a52=(a52+a62);
  a62=(a22*a01);
  a62=(a62*a50);
  a07=(a54*a17);
  a07=(a07*a09);
  a07=(a07*a12);
  a67=(a54*a17);
  a67=(a67*a08);
  a67=(a67*a11);
  a07=(a07+a67);
  a62=(a62*a07);
  a52=(a52+a62);
  a62=(a48*a26);
  a62=(a62*a42);
  a07=(a30*a41);
  a07=(a07*a65);
  a62=(a62+a07);
  a07=(a22*a01);
  a07=(a07*a50);
  a67=(a54*a17);
  a67=(a67*a05);
  a67=(a67*a12);
  a68=(a54*a17);
  a68=(a68*a04);
  a68=(a68*a11);
  a67=(a67+a68);
  a07=(a07*a67);
  a62=(a62+a07);
  a62=(a62/a24);
  a07=(a62*a20);
  a07=(a07*a24);
  a52=(a52-a07);
  a52=(a52/a63);
  a07=-1.1111111111111110e-01;
  a67=(a07*a17);
  a67=(a67*a21);
  a67=(a67*a11);
  a21=(a22*a23);
  a21=(a21*a01);
  a21=(a21*a11);
  a67=(a67+a21);
  a21=(a00*a01);
  a21=(a21*a19);
  a21=(a21*a25);
  a21=(a21*a11);
  a67=(a67+a21);
  a21=(a00*a01);
  a21=(a21*a12);
  a21=(a21*a16);
  a68=(a00*a01);
  a68=(a68*a11);
  a68=(a68*a15);
  a21=(a21+a68);
  a21=(a10*a21);
  a68=(a13*a42);
  a21=(a21+a68);
  a21=(a21*a29);
  a10=(a10*a65);
  a68=(a00*a01);
  a68=(a68*a12);
  a68=(a68*a15);
  a69=(a22*a01);
  a69=(a69*a16);
  a69=(a69*a11);
  a68=(a68+a69);
  a68=(a13*a68);
  a10=(a10+a68);
  a10=(a10*a47);
  a21=(a21+a10);
  a56=(a47*a56);
  a21=(a21-a56);
  a57=(a29*a57);
  a21=(a21-a57);
  a57=(a48*a42);
  a57=(a57*a55);
  a21=(a21+a57);
  a57=(a30*a65);
  a57=(a57*a37);
  a21=(a21+a57);
  a57=(a22*a01);
  a57=(a57*a50);
  a56=(a00*a01);
  a56=(a56*a58);
  a56=(a56*a11);
  a58=(a22*a01);
  a58=(a58*a61);
  a58=(a58*a12);
  a56=(a56+a58);
  a57=(a57*a56);
  a21=(a21+a57);
  a67=(a67-a21);
  a21=(a62*a18);
  a67=(a67-a21);
  a21=(a52*a66);
  a67=(a67-a21);
  a21=casadi_sq(a65);
  a21=(a21*a30);
  a30=casadi_sq(a42);
  a30=(a30*a48);
  a21=(a21+a30);
  a30=(a22*a01);
  a30=(a30*a50);
  a50=(a54*a17);
  a30=(a30*a50);
  a21=(a21+a30);
  a30=casadi_sq(a62);
  a30=(a30*a24);
  a21=(a21-a30);
  a30=casadi_sq(a52);
  a30=(a30*a63);
  a21=(a21-a30);
  a30=(a67/a21);
  a65=(a27*a65);
  a43=(a43+a45);
  a45=(a48*a06);
  a43=(a43+a45);
  a42=(a42*a43);
  a65=(a65+a42);
  a41=(a27*a41);
  a26=(a26*a43);
  a41=(a41+a26);
  a41=(a41/a24);
  a26=(a41*a62);
  a26=(a26*a24);
  a65=(a65-a26);
  a60=(a27*a60);
  a64=(a64*a43);
  a60=(a60+a64);
  a64=(a41*a20);
  a64=(a64*a24);
  a60=(a60-a64);
  a60=(a60/a63);
  a64=(a60*a52);
  a64=(a64*a63);
  a65=(a65-a64);
  a65=(a65/a21);
  a64=(a06*a15);
  a26=arg[2]? arg[2][8] : 0;
  a26=(a26*a16);
  a26=(a64+a26);
  a23=(a23*a26);
  a19=(a19*a25);
  a28=(a28*a16);
  a64=(a64+a28);
  a44=(a44*a15);
  a64=(a64+a44);
  a19=(a19*a64);
  a23=(a23-a19);
  a19=(a46*a55);
  a27=(a27*a37);
  a19=(a19+a27);
  a47=(a47*a32);
  a19=(a19+a47);
  a29=(a29*a49);
  a19=(a19-a29);
  a48=(a48*a06);
  a48=(a48*a55);
  a19=(a19+a48);
  a23=(a23-a19);
  a18=(a41*a18);
  a23=(a23-a18);
  a66=(a60*a66);
  a23=(a23-a66);
  a67=(a65*a67);
  a23=(a23-a67);
  a67=arg[2]? arg[2][5] : 0;
  a66=arg[2]? arg[2][14] : 0;
  a67=(a67+a66);
  a46=(a46*a06);
  a67=(a67+a46);
  a43=(a06*a43);
  a67=(a67+a43);
  a43=casadi_sq(a41);
  a43=(a43*a24);
  a67=(a67-a43);
  a43=casadi_sq(a60);
  a43=(a43*a63);
  a67=(a67-a43);
  a43=casadi_sq(a65);
  a43=(a43*a21);
  a67=(a67-a43);
  a23=(a23/a67);
  a43=(a65*a23);
  a30=(a30-a43);
  a43=(a52*a30);
  a59=(a59-a43);
  a43=(a60*a23);
  a59=(a59-a43);
  a43=(a20*a59);
  a53=(a53-a43);
  a43=(a62*a30);
  a53=(a53-a43);
  a43=(a41*a23);
  a53=(a53-a43);
  a53=(a14*a53);
  a43=(a00*a01);
  a43=(a43*a08);
  a59=(a43*a59);
  a53=(a53+a59);
  a59=(a00*a01);
  a59=(a59*a11);
  a30=(a59*a30);
  a53=(a53+a30);
  a30=(a06*a15);
  a46=(a30*a23);
  a53=(a53-a46);
  a02=(a02+a53);
  if (res[0]!=0) res[0][0]=a02;
  if (res[0]!=0) res[0][1]=a23;
  a53=(a00*a01);
  a46=arg[2]? arg[2][20] : 0;
  a66=arg[2]? arg[2][19] : 0;
  a18=arg[2]? arg[2][22] : 0;
  a19=arg[1]? arg[1][0] : 0;
  a18=(a18+a19);
  a19=(a35/a51);
  a19=atan(a19);
  a18=(a18+a19);
  a48=casadi_sq(a18);
  a66=(a66*a48);
  a46=(a46+a66);
  a66=casadi_sq(a35);
  a48=casadi_sq(a51);
  a48=(a66+a48);
  a55=(a46*a48);
  a29=1.;
  a49=casadi_sq(a51);
  a66=(a66/a49);
  a66=(a29+a66);
  a66=sqrt(a66);
  a49=(a15/a66);
  a47=(1./a66);
  a32=(a47/a51);
  a32=(a32*a35);
  a32=(a32*a16);
  a49=(a49-a32);
  a55=(a55*a49);
  a49=arg[2]? arg[2][21] : 0;
  a32=(a49*a48);
  a27=(a16/a66);
  a37=(a47/a51);
  a37=(a37*a35);
  a37=(a37*a15);
  a27=(a27+a37);
  a32=(a32*a27);
  a32=(a32*a18);
  a55=(a55-a32);
  a53=(a53*a55);
  a53=(a53*a04);
  a32=(a00*a01);
  a37=arg[2]? arg[2][24] : 0;
  a64=arg[2]? arg[2][23] : 0;
  a44=arg[1]? arg[1][1] : 0;
  a28=arg[2]? arg[2][16] : 0;
  a25=(a28*a16);
  a25=(a25-a30);
  a26=(a13*a25);
  a26=(a26+a31);
  a26=(a26+a33);
  a26=(a26+a34);
  a42=(a26*a16);
  a28=(a28*a15);
  a45=(a06*a16);
  a28=(a28+a45);
  a13=(a13*a28);
  a13=(a36+a13);
  a13=(a13+a38);
  a13=(a13+a39);
  a13=(a13+a40);
  a50=(a13*a15);
  a42=(a42+a50);
  a13=(a13*a16);
  a26=(a26*a15);
  a13=(a13-a26);
  a26=(a42/a13);
  a26=atan(a26);
  a44=(a44+a26);
  a26=casadi_sq(a44);
  a64=(a64*a26);
  a37=(a37+a64);
  a64=casadi_sq(a42);
  a26=casadi_sq(a13);
  a26=(a64+a26);
  a50=(a37*a26);
  a57=casadi_sq(a13);
  a64=(a64/a57);
  a64=(a29+a64);
  a64=sqrt(a64);
  a57=(a15/a64);
  a56=(1./a64);
  a58=(a56/a13);
  a58=(a58*a42);
  a58=(a58*a16);
  a57=(a57-a58);
  a50=(a50*a57);
  a57=arg[2]? arg[2][25] : 0;
  a58=(a57*a44);
  a58=(a58*a26);
  a61=(a16/a64);
  a10=(a56/a13);
  a10=(a10*a42);
  a10=(a10*a15);
  a61=(a61+a10);
  a58=(a58*a61);
  a50=(a50-a58);
  a32=(a32*a50);
  a32=(a32*a04);
  a53=(a53+a32);
  a32=(a22*a01);
  a49=(a49*a48);
  a47=(a47/a51);
  a47=(a47*a35);
  a47=(a47*a16);
  a66=(a15/a66);
  a47=(a47-a66);
  a49=(a49*a47);
  a49=(a49*a18);
  a46=(a46*a48);
  a46=(a46*a27);
  a49=(a49-a46);
  a32=(a32*a49);
  a32=(a32*a05);
  a53=(a53+a32);
  a32=(a22*a01);
  a57=(a57*a44);
  a57=(a57*a26);
  a56=(a56/a13);
  a56=(a56*a42);
  a56=(a56*a16);
  a64=(a15/a64);
  a56=(a56-a64);
  a57=(a57*a56);
  a37=(a37*a26);
  a37=(a37*a61);
  a57=(a57-a37);
  a32=(a32*a57);
  a32=(a32*a05);
  a53=(a53+a32);
  a32=(a07*a17);
  a37=arg[2]? arg[2][18] : 0;
  a61=arg[2]? arg[2][17] : 0;
  a26=(a36+a38);
  a56=(a26*a04);
  a64=(a00*a01);
  a64=(a64*a03);
  a64=(a64*a05);
  a64=(a64*a04);
  a56=(a56+a64);
  a26=(a26*a05);
  a64=(a22*a01);
  a64=(a64*a03);
  a03=casadi_sq(a04);
  a64=(a64*a03);
  a26=(a26+a64);
  a64=(a56/a26);
  a64=atan(a64);
  a64=casadi_sq(a64);
  a64=(a61*a64);
  a64=(a37+a64);
  a32=(a32*a64);
  a03=casadi_sq(a26);
  a42=casadi_sq(a56);
  a03=(a03+a42);
  a32=(a32*a03);
  a13=casadi_sq(a26);
  a42=(a42/a13);
  a42=(a29+a42);
  a42=sqrt(a42);
  a13=(a04/a42);
  a44=(1./a42);
  a46=(a44/a26);
  a46=(a46*a56);
  a46=(a46*a05);
  a13=(a13-a46);
  a32=(a32*a13);
  a32=(a32*a04);
  a53=(a53+a32);
  a32=(a07*a17);
  a13=(a31+a33);
  a46=(a13*a09);
  a18=(a36+a38);
  a18=(a18+a39);
  a66=(a18*a08);
  a46=(a46+a66);
  a18=(a18*a09);
  a13=(a13*a08);
  a18=(a18-a13);
  a13=(a46/a18);
  a13=atan(a13);
  a13=casadi_sq(a13);
  a13=(a61*a13);
  a13=(a37+a13);
  a32=(a32*a13);
  a66=casadi_sq(a46);
  a35=casadi_sq(a18);
  a35=(a66+a35);
  a32=(a32*a35);
  a51=casadi_sq(a18);
  a66=(a66/a51);
  a66=(a29+a66);
  a66=sqrt(a66);
  a51=(a08/a66);
  a58=(1./a66);
  a10=(a58/a18);
  a10=(a10*a46);
  a10=(a10*a09);
  a51=(a51-a10);
  a32=(a32*a51);
  a32=(a32*a04);
  a53=(a53+a32);
  a32=(a07*a17);
  a31=(a31+a33);
  a31=(a31+a34);
  a34=(a31*a12);
  a36=(a36+a38);
  a36=(a36+a39);
  a36=(a36+a40);
  a40=(a36*a11);
  a34=(a34+a40);
  a36=(a36*a12);
  a31=(a31*a11);
  a36=(a36-a31);
  a31=(a34/a36);
  a31=atan(a31);
  a31=casadi_sq(a31);
  a61=(a61*a31);
  a37=(a37+a61);
  a32=(a32*a37);
  a61=casadi_sq(a34);
  a31=casadi_sq(a36);
  a31=(a61+a31);
  a32=(a32*a31);
  a40=casadi_sq(a36);
  a61=(a61/a40);
  a29=(a29+a61);
  a29=sqrt(a29);
  a61=(a11/a29);
  a40=(1./a29);
  a39=(a40/a36);
  a39=(a39*a34);
  a39=(a39*a12);
  a61=(a61-a39);
  a32=(a32*a61);
  a32=(a32*a04);
  a53=(a53+a32);
  a32=(a54*a17);
  a32=(a32*a64);
  a32=(a32*a03);
  a42=(a05/a42);
  a44=(a44/a26);
  a44=(a44*a56);
  a44=(a44*a04);
  a42=(a42+a44);
  a32=(a32*a42);
  a32=(a32*a05);
  a53=(a53-a32);
  a32=(a54*a17);
  a32=(a32*a13);
  a32=(a32*a35);
  a66=(a09/a66);
  a58=(a58/a18);
  a58=(a58*a46);
  a58=(a58*a08);
  a66=(a66+a58);
  a32=(a32*a66);
  a32=(a32*a05);
  a53=(a53-a32);
  a32=(a54*a17);
  a32=(a32*a37);
  a32=(a32*a31);
  a29=(a12/a29);
  a40=(a40/a36);
  a40=(a40*a34);
  a40=(a40*a11);
  a29=(a29+a40);
  a32=(a32*a29);
  a32=(a32*a05);
  a53=(a53-a32);
  a32=arg[2]? arg[2][26] : 0;
  a40=(a00*a32);
  a40=(a40*a01);
  a40=(a40*a48);
  a40=(a40*a27);
  a40=(a40*a19);
  a40=(a40*a04);
  a53=(a53-a40);
  a40=(a22*a32);
  a40=(a40*a01);
  a40=(a40*a48);
  a40=(a40*a47);
  a40=(a40*a19);
  a40=(a40*a05);
  a53=(a53+a40);
  a24=(a53/a24);
  a40=(a00*a01);
  a40=(a40*a55);
  a40=(a40*a08);
  a05=(a00*a01);
  a05=(a05*a50);
  a05=(a05*a08);
  a40=(a40+a05);
  a05=(a22*a01);
  a05=(a05*a49);
  a05=(a05*a09);
  a40=(a40+a05);
  a05=(a22*a01);
  a05=(a05*a57);
  a05=(a05*a09);
  a40=(a40+a05);
  a05=(a07*a17);
  a05=(a05*a13);
  a05=(a05*a35);
  a05=(a05*a51);
  a05=(a05*a08);
  a40=(a40+a05);
  a05=(a07*a17);
  a05=(a05*a37);
  a05=(a05*a31);
  a05=(a05*a61);
  a05=(a05*a08);
  a40=(a40+a05);
  a05=(a54*a17);
  a05=(a05*a13);
  a05=(a05*a35);
  a05=(a05*a66);
  a05=(a05*a09);
  a40=(a40-a05);
  a05=(a54*a17);
  a05=(a05*a37);
  a05=(a05*a31);
  a05=(a05*a29);
  a05=(a05*a09);
  a40=(a40-a05);
  a05=(a00*a32);
  a05=(a05*a01);
  a05=(a05*a48);
  a05=(a05*a27);
  a05=(a05*a19);
  a05=(a05*a08);
  a40=(a40-a05);
  a05=(a22*a32);
  a05=(a05*a01);
  a05=(a05*a48);
  a05=(a05*a47);
  a05=(a05*a19);
  a05=(a05*a09);
  a40=(a40+a05);
  a05=(a20*a53);
  a40=(a40-a05);
  a63=(a40/a63);
  a05=(a00*a01);
  a05=(a05*a55);
  a05=(a05*a11);
  a09=(a00*a01);
  a09=(a09*a50);
  a09=(a09*a11);
  a05=(a05+a09);
  a09=(a22*a01);
  a09=(a09*a49);
  a09=(a09*a12);
  a05=(a05+a09);
  a09=(a22*a01);
  a09=(a09*a57);
  a09=(a09*a12);
  a05=(a05+a09);
  a07=(a07*a17);
  a07=(a07*a37);
  a07=(a07*a31);
  a07=(a07*a61);
  a07=(a07*a11);
  a05=(a05+a07);
  a54=(a54*a17);
  a54=(a54*a37);
  a54=(a54*a31);
  a54=(a54*a29);
  a54=(a54*a12);
  a05=(a05-a54);
  a00=(a00*a32);
  a00=(a00*a01);
  a00=(a00*a48);
  a00=(a00*a27);
  a00=(a00*a19);
  a00=(a00*a11);
  a05=(a05-a00);
  a22=(a22*a32);
  a22=(a22*a01);
  a22=(a22*a48);
  a22=(a22*a47);
  a22=(a22*a19);
  a22=(a22*a12);
  a05=(a05+a22);
  a22=(a62*a53);
  a05=(a05-a22);
  a22=(a52*a40);
  a05=(a05-a22);
  a21=(a05/a21);
  a25=(a25*a50);
  a28=(a28*a57);
  a25=(a25+a28);
  a49=(a06*a49);
  a49=(a49*a16);
  a25=(a25+a49);
  a06=(a06*a55);
  a06=(a06*a15);
  a25=(a25-a06);
  a06=(a32*a48);
  a55=arg[2]? arg[2][27] : 0;
  a15=(a55*a15);
  a45=(a45-a15);
  a06=(a06*a45);
  a06=(a06*a47);
  a06=(a06*a19);
  a25=(a25+a06);
  a32=(a32*a48);
  a55=(a55*a16);
  a55=(a55+a30);
  a32=(a32*a55);
  a32=(a32*a27);
  a32=(a32*a19);
  a25=(a25+a32);
  a53=(a41*a53);
  a25=(a25-a53);
  a40=(a60*a40);
  a25=(a25-a40);
  a05=(a65*a05);
  a25=(a25-a05);
  a25=(a25/a67);
  a65=(a65*a25);
  a21=(a21-a65);
  a52=(a52*a21);
  a63=(a63-a52);
  a60=(a60*a25);
  a63=(a63-a60);
  a20=(a20*a63);
  a24=(a24-a20);
  a62=(a62*a21);
  a24=(a24-a62);
  a41=(a41*a25);
  a24=(a24-a41);
  a14=(a14*a24);
  a43=(a43*a63);
  a14=(a14+a43);
  a59=(a59*a21);
  a14=(a14+a59);
  a30=(a30*a25);
  a14=(a14-a30);
  if (res[1]!=0) res[1][0]=a14;
  if (res[1]!=0) res[1][1]=a25;
  a02=(a02+a14);
  if (res[2]!=0) res[2][0]=a02;
  a23=(a23+a25);
  if (res[2]!=0) res[2][1]=a23;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_lie(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_lie_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_lie_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_lie_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_lie_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_lie_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_lie_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_lie_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_lie_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_lie_name_out(casadi_int i) {
  switch (i) {
    case 0: return "H";
    case 1: return "G";
    case 2: return "phi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_lie_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_lie_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_lie_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_lie_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n3_T:(x[8],p[31])->(z[4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8;
  a0=arg[1]? arg[1][15] : 0;
  a1=arg[0]? arg[0][3] : 0;
  a2=cos(a1);
  a2=(a0*a2);
  a3=3.3333333333333331e-01;
  a4=arg[1]? arg[1][0] : 0;
  a5=(a3*a4);
  a6=arg[0]? arg[0][0] : 0;
  a7=cos(a6);
  a5=(a5*a7);
  a2=(a2+a5);
  a5=(a3*a4);
  a7=arg[0]? arg[0][1] : 0;
  a8=cos(a7);
  a5=(a5*a8);
  a2=(a2+a5);
  a3=(a3*a4);
  a5=arg[0]? arg[0][2] : 0;
  a8=cos(a5);
  a3=(a3*a8);
  a2=(a2+a3);
  if (res[0]!=0) res[0][0]=a2;
  if (res[0]!=0) res[0][1]=a1;
  a2=-3.3333333333333331e-01;
  a3=(a2*a4);
  a8=arg[0]? arg[0][4] : 0;
  a3=(a3*a8);
  a6=sin(a6);
  a3=(a3*a6);
  a6=arg[0]? arg[0][7] : 0;
  a0=(a0*a6);
  a1=sin(a1);
  a0=(a0*a1);
  a3=(a3-a0);
  a0=(a2*a4);
  a1=arg[0]? arg[0][5] : 0;
  a0=(a0*a1);
  a7=sin(a7);
  a0=(a0*a7);
  a3=(a3+a0);
  a2=(a2*a4);
  a4=arg[0]? arg[0][6] : 0;
  a2=(a2*a4);
  a5=sin(a5);
  a2=(a2*a5);
  a3=(a3+a2);
  if (res[0]!=0) res[0][2]=a3;
  if (res[0]!=0) res[0][3]=a6;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_T(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_T_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_T_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_T_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_T_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_T_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_T_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_T_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_T_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_T_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_T_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_T_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_T_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_T_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n3_energy:(x[8],p[31])->(kinetic,potential) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30;
  a00=5.0000000000000000e-01;
  a01=arg[0]? arg[0][7] : 0;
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
  a07=arg[1]? arg[1][29] : 0;
  a08=arg[1]? arg[1][15] : 0;
  a09=(a08*a01);
  a10=arg[0]? arg[0][3] : 0;
  a11=cos(a10);
  a09=(a09*a11);
  a09=(a07+a09);
  a12=3.3333333333333331e-01;
  a13=arg[1]? arg[1][0] : 0;
  a14=(a12*a13);
  a15=arg[0]? arg[0][4] : 0;
  a14=(a14*a15);
  a16=arg[0]? arg[0][0] : 0;
  a17=cos(a16);
  a14=(a14*a17);
  a09=(a09+a14);
  a18=(a12*a13);
  a19=arg[0]? arg[0][5] : 0;
  a18=(a18*a19);
  a20=arg[0]? arg[0][1] : 0;
  a21=cos(a20);
  a18=(a18*a21);
  a09=(a09+a18);
  a22=(a12*a13);
  a23=arg[0]? arg[0][6] : 0;
  a22=(a22*a23);
  a24=arg[0]? arg[0][2] : 0;
  a25=cos(a24);
  a22=(a22*a25);
  a09=(a09+a22);
  a26=(a09*a11);
  a27=-3.3333333333333331e-01;
  a28=(a27*a13);
  a28=(a28*a15);
  a16=sin(a16);
  a28=(a28*a16);
  a29=(a08*a01);
  a10=sin(a10);
  a29=(a29*a10);
  a29=(a28-a29);
  a30=(a27*a13);
  a30=(a30*a19);
  a20=sin(a20);
  a30=(a30*a20);
  a29=(a29+a30);
  a20=(a27*a13);
  a20=(a20*a23);
  a24=sin(a24);
  a20=(a20*a24);
  a29=(a29+a20);
  a24=(a29*a10);
  a26=(a26-a24);
  a24=(a04*a26);
  a03=(a03+a24);
  a24=arg[1]? arg[1][13] : 0;
  a23=arg[1]? arg[1][6] : 0;
  a19=(a05*a23);
  a24=(a24-a19);
  a29=(a29*a11);
  a09=(a09*a10);
  a29=(a29+a09);
  a09=(a24*a29);
  a03=(a03+a09);
  a02=(a02*a03);
  a04=(a01*a04);
  a03=arg[1]? arg[1][10] : 0;
  a03=(a03+a05);
  a03=(a03*a26);
  a04=(a04+a03);
  a04=(a00*a04);
  a04=(a04*a26);
  a02=(a02+a04);
  a01=(a01*a24);
  a24=arg[1]? arg[1][12] : 0;
  a24=(a24+a05);
  a24=(a24*a29);
  a01=(a01+a24);
  a00=(a00*a01);
  a00=(a00*a29);
  a02=(a02+a00);
  a00=1.6666666666666666e-01;
  a29=(a00*a13);
  a01=arg[1]? arg[1][2] : 0;
  a24=arg[1]? arg[1][1] : 0;
  a01=(a01+a24);
  a29=(a29*a01);
  a04=(a07+a14);
  a04=casadi_sq(a04);
  a26=1.1111111111111110e-01;
  a03=casadi_sq(a13);
  a26=(a26*a03);
  a15=casadi_sq(a15);
  a26=(a26*a15);
  a16=casadi_sq(a16);
  a26=(a26*a16);
  a04=(a04+a26);
  a29=(a29*a04);
  a02=(a02+a29);
  a29=(a00*a13);
  a29=(a29*a01);
  a04=(a28+a30);
  a04=casadi_sq(a04);
  a26=(a07+a14);
  a26=(a26+a18);
  a26=casadi_sq(a26);
  a04=(a04+a26);
  a29=(a29*a04);
  a02=(a02+a29);
  a00=(a00*a13);
  a00=(a00*a01);
  a28=(a28+a30);
  a28=(a28+a20);
  a28=casadi_sq(a28);
  a07=(a07+a14);
  a07=(a07+a18);
  a07=(a07+a22);
  a07=casadi_sq(a07);
  a28=(a28+a07);
  a00=(a00*a28);
  a02=(a02+a00);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[1]? arg[1][28] : 0;
  a05=(a02*a05);
  a23=(a23*a10);
  a08=(a08*a11);
  a23=(a23-a08);
  a06=(a06*a11);
  a23=(a23-a06);
  a06=(a27*a13);
  a06=(a06*a17);
  a23=(a23+a06);
  a11=(a27*a13);
  a11=(a11*a21);
  a23=(a23+a11);
  a27=(a27*a13);
  a27=(a27*a25);
  a23=(a23+a27);
  a05=(a05*a23);
  a23=arg[1]? arg[1][9] : 0;
  a25=arg[1]? arg[1][8] : 0;
  a25=(a25*a10);
  a25=(a25-a08);
  a25=(a25+a06);
  a25=(a25+a11);
  a25=(a25+a27);
  a23=(a23*a25);
  a05=(a05-a23);
  a23=-1.1111111111111110e-01;
  a23=(a23*a03);
  a02=(a02*a24);
  a24=arg[1]? arg[1][3] : 0;
  a02=(a02-a24);
  a23=(a23*a02);
  a23=(a23*a17);
  a05=(a05+a23);
  a23=(a12*a13);
  a23=(a23*a02);
  a17=(a06+a11);
  a23=(a23*a17);
  a05=(a05+a23);
  a12=(a12*a13);
  a12=(a12*a02);
  a06=(a06+a11);
  a06=(a06+a27);
  a12=(a12*a06);
  a05=(a05+a12);
  if (res[1]!=0) res[1][0]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_energy(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_energy_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_energy_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_energy_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_energy_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_energy_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_energy_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_energy_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_energy_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_energy_name_out(casadi_int i) {
  switch (i) {
    case 0: return "kinetic";
    case 1: return "potential";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_energy_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_energy_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_energy_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_energy_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n3_flow:(x[8],p[31])->(vx[5]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[1]? arg[1][29] : 0;
  a01=3.3333333333333331e-01;
  a02=arg[1]? arg[1][0] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][4] : 0;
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
  a06=(a01*a02);
  a08=arg[0]? arg[0][5] : 0;
  a06=(a06*a08);
  a09=arg[0]? arg[0][1] : 0;
  a10=cos(a09);
  a06=(a06*a10);
  a07=(a07+a06);
  a07=(a07*a10);
  a10=-3.3333333333333331e-01;
  a11=(a10*a02);
  a11=(a11*a04);
  a11=(a11*a05);
  a05=(a10*a02);
  a05=(a05*a08);
  a09=sin(a09);
  a05=(a05*a09);
  a08=(a11+a05);
  a08=(a08*a09);
  a07=(a07-a08);
  if (res[0]!=0) res[0][1]=a07;
  a07=(a00+a03);
  a07=(a07+a06);
  a01=(a01*a02);
  a08=arg[0]? arg[0][6] : 0;
  a01=(a01*a08);
  a09=arg[0]? arg[0][2] : 0;
  a04=cos(a09);
  a01=(a01*a04);
  a07=(a07+a01);
  a07=(a07*a04);
  a04=(a11+a05);
  a10=(a10*a02);
  a10=(a10*a08);
  a09=sin(a09);
  a10=(a10*a09);
  a04=(a04+a10);
  a04=(a04*a09);
  a07=(a07-a04);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[1]? arg[1][15] : 0;
  a04=arg[0]? arg[0][7] : 0;
  a09=(a07*a04);
  a08=arg[0]? arg[0][3] : 0;
  a02=cos(a08);
  a09=(a09*a02);
  a09=(a00+a09);
  a09=(a09+a03);
  a09=(a09+a06);
  a09=(a09+a01);
  a09=(a09*a02);
  a12=(a07*a04);
  a08=sin(a08);
  a12=(a12*a08);
  a12=(a11-a12);
  a12=(a12+a05);
  a12=(a12+a10);
  a12=(a12*a08);
  a09=(a09-a12);
  if (res[0]!=0) res[0][3]=a09;
  a09=arg[1]? arg[1][16] : 0;
  a12=(a09*a08);
  a13=(a07*a02);
  a12=(a12+a13);
  a12=(a04*a12);
  a00=(a00+a12);
  a00=(a00+a03);
  a00=(a00+a06);
  a00=(a00+a01);
  a00=(a00*a02);
  a09=(a09*a02);
  a07=(a07*a08);
  a09=(a09-a07);
  a04=(a04*a09);
  a04=(a04+a11);
  a04=(a04+a05);
  a04=(a04+a10);
  a04=(a04*a08);
  a00=(a00-a04);
  if (res[0]!=0) res[0][4]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_flow(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n3_flow_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n3_flow_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_flow_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n3_flow_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_flow_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n3_flow_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n3_flow_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_flow_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n3_flow_name_out(casadi_int i) {
  switch (i) {
    case 0: return "vx";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_flow_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n3_flow_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n3_flow_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n3_flow_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


