/* GENERATED FILE: do NOT edit by hand.
 * Static balance (equilibria, constraint forces at rest) and its Jacobian of the tuvgen towed-underwater-vehicle model, n = 1 cable segments.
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
  #define CASADI_PREFIX(ID) tuv_n1_statics_ ## ID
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
CASADI_SYMBOL_EXPORT void tuv_n1_statics_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int tuv_n1_statics_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int tuv_n1_statics_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {4, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {40, 1, 1};
static const casadi_int casadi_s3[3] = {2, 2, 1};
static const casadi_int casadi_s4[3] = {1, 1, 1};
static const casadi_int casadi_s5[11] = 
  {2, 4, 0, 2, 4, 4, 4, 0,
  1, 0, 1};
static const casadi_int casadi_s6[10] = 
  {2, 4, 0, 1, 3, 3, 3, 0,
  0, 1};

/* tuv_n1_statics:(x[4],u[2],p[40])->(r[2],E[2x2],y[2],T,F_tow[2],F_vehicle[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64;
  a00=arg[2]? arg[2][9] : 0;
  a01=arg[2]? arg[2][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=sin(a03);
  a02=(a02*a04);
  a05=casadi_sq(a01);
  a06=arg[2]? arg[2][31] : 0;
  a07=arg[2]? arg[2][1] : 0;
  a08=(a06*a07);
  a09=arg[2]? arg[2][3] : 0;
  a08=(a08-a09);
  a09=(a05*a08);
  a09=(a09*a04);
  a02=(a02-a09);
  a09=(a01*a06);
  a10=arg[2]? arg[2][4] : 0;
  a09=(a09*a10);
  a09=(a09*a04);
  a02=(a02-a09);
  a09=arg[2]? arg[2][2] : 0;
  a09=(a09+a07);
  a07=(a01*a09);
  a11=arg[2]? arg[2][34] : 0;
  a12=(a01*a11);
  a03=cos(a03);
  a12=(a12*a03);
  a13=arg[2]? arg[2][39] : 0;
  a14=(a01*a13);
  a14=(a14*a04);
  a12=(a12-a14);
  a07=(a07*a12);
  a12=arg[2]? arg[2][10] : 0;
  a12=(a12+a10);
  a14=(a01*a03);
  a15=arg[0]? arg[0][1] : 0;
  a16=cos(a15);
  a14=(a14*a16);
  a17=(a01*a04);
  a18=sin(a15);
  a17=(a17*a18);
  a14=(a14+a17);
  a17=(a12*a14);
  a19=(a11*a16);
  a20=(a13*a18);
  a21=(a19-a20);
  a17=(a17*a21);
  a07=(a07+a17);
  a17=arg[2]? arg[2][12] : 0;
  a17=(a17+a10);
  a22=(a01*a03);
  a22=(a22*a18);
  a23=(a01*a16);
  a23=(a23*a04);
  a22=(a22-a23);
  a23=(a17*a22);
  a24=(a11*a18);
  a25=(a13*a16);
  a26=(a24+a25);
  a23=(a23*a26);
  a07=(a07+a23);
  a02=(a02-a07);
  a07=arg[2]? arg[2][24] : 0;
  a23=arg[2]? arg[2][38] : 0;
  a27=(a23*a16);
  a28=arg[2]? arg[2][33] : 0;
  a29=arg[2]? arg[2][35] : 0;
  a30=(a28-a29);
  a31=arg[2]? arg[2][36] : 0;
  a32=arg[2]? arg[2][37] : 0;
  a33=(a01*a03);
  a34=(a32+a33);
  a35=arg[2]? arg[2][15] : 0;
  a36=(a35*a16);
  a34=(a34+a36);
  a37=(a31*a34);
  a30=(a30-a37);
  a37=(a30*a18);
  a37=(a27+a37);
  a38=casadi_sq(a37);
  a30=(a30*a16);
  a39=(a23*a18);
  a30=(a30-a39);
  a40=casadi_sq(a30);
  a40=(a38+a40);
  a41=(a07*a40);
  a42=1.;
  a43=casadi_sq(a30);
  a38=(a38/a43);
  a38=(a42+a38);
  a38=sqrt(a38);
  a43=(1./a38);
  a44=(a43/a30);
  a44=(a44*a37);
  a44=(a44*a16);
  a45=(a18/a38);
  a44=(a44-a45);
  a41=(a41*a44);
  a45=arg[2]? arg[2][25] : 0;
  a46=arg[1]? arg[1][0] : 0;
  a45=(a45+a46);
  a46=(a37/a30);
  a46=atan(a46);
  a45=(a45+a46);
  a41=(a41*a45);
  a47=arg[2]? arg[2][23] : 0;
  a48=arg[2]? arg[2][22] : 0;
  a49=casadi_sq(a45);
  a48=(a48*a49);
  a47=(a47+a48);
  a48=(a47*a40);
  a49=(a16/a38);
  a50=(a43/a30);
  a50=(a50*a37);
  a50=(a50*a18);
  a49=(a49+a50);
  a48=(a48*a49);
  a41=(a41-a48);
  a48=(a01*a41);
  a48=(a48*a03);
  a50=arg[2]? arg[2][28] : 0;
  a51=arg[1]? arg[1][1] : 0;
  a52=(a23*a16);
  a53=(a28-a29);
  a54=(a32+a33);
  a55=arg[2]? arg[2][16] : 0;
  a56=(a55*a18);
  a54=(a54+a56);
  a54=(a54+a36);
  a54=(a31*a54);
  a53=(a53-a54);
  a54=(a53*a18);
  a52=(a52+a54);
  a53=(a53*a16);
  a54=(a23*a18);
  a53=(a53-a54);
  a54=(a52/a53);
  a54=atan(a54);
  a51=(a51+a54);
  a54=(a50*a51);
  a57=casadi_sq(a52);
  a58=casadi_sq(a53);
  a58=(a57+a58);
  a54=(a54*a58);
  a59=casadi_sq(a53);
  a57=(a57/a59);
  a57=(a42+a57);
  a57=sqrt(a57);
  a59=(1./a57);
  a60=(a59/a53);
  a60=(a60*a52);
  a60=(a60*a16);
  a61=(a18/a57);
  a60=(a60-a61);
  a54=(a54*a60);
  a61=arg[2]? arg[2][27] : 0;
  a62=arg[2]? arg[2][26] : 0;
  a63=casadi_sq(a51);
  a62=(a62*a63);
  a61=(a61+a62);
  a62=(a61*a58);
  a63=(a16/a57);
  a64=(a59/a53);
  a64=(a64*a52);
  a64=(a64*a18);
  a63=(a63+a64);
  a62=(a62*a63);
  a54=(a54-a62);
  a62=(a01*a54);
  a62=(a62*a03);
  a48=(a48+a62);
  a62=(a47*a40);
  a38=(a18/a38);
  a43=(a43/a30);
  a43=(a43*a37);
  a43=(a43*a16);
  a38=(a38-a43);
  a62=(a62*a38);
  a43=(a07*a40);
  a43=(a43*a49);
  a43=(a43*a45);
  a62=(a62-a43);
  a43=(a01*a62);
  a43=(a43*a04);
  a48=(a48-a43);
  a43=(a61*a58);
  a57=(a18/a57);
  a59=(a59/a53);
  a59=(a59*a52);
  a59=(a59*a16);
  a57=(a57-a59);
  a43=(a43*a57);
  a59=(a50*a51);
  a59=(a59*a58);
  a59=(a59*a63);
  a43=(a43-a59);
  a59=(a01*a43);
  a59=(a59*a04);
  a48=(a48-a59);
  a59=arg[2]? arg[2][18] : 0;
  a52=arg[2]? arg[2][17] : 0;
  a53=(a23*a03);
  a37=(a28-a29);
  a32=(a32+a33);
  a31=(a31*a32);
  a37=(a37-a31);
  a31=(a37*a04);
  a53=(a53+a31);
  a37=(a37*a03);
  a31=(a23*a04);
  a37=(a37-a31);
  a31=(a53/a37);
  a31=atan(a31);
  a31=casadi_sq(a31);
  a52=(a52*a31);
  a59=(a59+a52);
  a52=(a05*a59);
  a31=casadi_sq(a53);
  a32=casadi_sq(a37);
  a32=(a31+a32);
  a52=(a52*a32);
  a33=casadi_sq(a37);
  a31=(a31/a33);
  a42=(a42+a31);
  a42=sqrt(a42);
  a31=(a03/a42);
  a33=(1./a42);
  a30=(a33/a37);
  a30=(a30*a53);
  a30=(a30*a04);
  a31=(a31+a30);
  a52=(a52*a31);
  a52=(a52*a03);
  a48=(a48-a52);
  a52=(a05*a59);
  a52=(a52*a32);
  a42=(a04/a42);
  a33=(a33/a37);
  a33=(a33*a53);
  a33=(a33*a03);
  a42=(a42-a33);
  a52=(a52*a42);
  a52=(a52*a04);
  a48=(a48-a52);
  a52=arg[2]? arg[2][29] : 0;
  a33=(a52*a01);
  a33=(a33*a40);
  a33=(a33*a44);
  a33=(a33*a46);
  a33=(a33*a03);
  a48=(a48+a33);
  a33=(a52*a01);
  a33=(a33*a40);
  a33=(a33*a49);
  a33=(a33*a46);
  a33=(a33*a04);
  a48=(a48+a33);
  a02=(a02+a48);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a35*a18);
  a48=arg[2]? arg[2][8] : 0;
  a48=(a48*a16);
  a48=(a02+a48);
  a48=(a00*a48);
  a33=(a06*a10);
  a53=arg[2]? arg[2][6] : 0;
  a37=(a53*a16);
  a02=(a02+a37);
  a37=arg[2]? arg[2][7] : 0;
  a30=(a37*a18);
  a02=(a02+a30);
  a33=(a33*a02);
  a48=(a48-a33);
  a33=arg[2]? arg[2][11] : 0;
  a37=(a10*a37);
  a02=(a33+a37);
  a30=(a02*a21);
  a64=arg[2]? arg[2][13] : 0;
  a53=(a10*a53);
  a64=(a64-a53);
  a26=(a64*a26);
  a30=(a30+a26);
  a28=(a28-a29);
  a29=(a28*a16);
  a26=(a29-a39);
  a26=(a12*a26);
  a23=(a23*a16);
  a53=(a28*a18);
  a23=(a23+a53);
  a26=(a26*a23);
  a30=(a30+a26);
  a28=(a28*a18);
  a27=(a27+a28);
  a27=(a17*a27);
  a29=(a29-a39);
  a27=(a27*a29);
  a30=(a30-a27);
  a27=(a12*a35);
  a27=(a27*a21);
  a30=(a30+a27);
  a48=(a48-a30);
  a55=(a55*a16);
  a30=(a35*a18);
  a55=(a55-a30);
  a55=(a55*a43);
  a56=(a56+a36);
  a56=(a56*a54);
  a55=(a55+a56);
  a56=(a35*a41);
  a56=(a56*a16);
  a55=(a55+a56);
  a56=(a35*a62);
  a56=(a56*a18);
  a55=(a55-a56);
  a56=(a52*a40);
  a27=arg[2]? arg[2][30] : 0;
  a21=(a27*a18);
  a36=(a36-a21);
  a56=(a56*a36);
  a56=(a56*a44);
  a56=(a56*a46);
  a55=(a55+a56);
  a56=(a52*a40);
  a27=(a27*a16);
  a27=(a27+a30);
  a56=(a56*a27);
  a56=(a56*a49);
  a56=(a56*a46);
  a55=(a55+a56);
  a48=(a48+a55);
  if (res[0]!=0) res[0][1]=a48;
  a48=casadi_sq(a14);
  a48=(a48*a12);
  a55=casadi_sq(a22);
  a55=(a55*a17);
  a48=(a48+a55);
  a55=(a01*a09);
  a55=(a55*a05);
  a48=(a48+a55);
  if (res[1]!=0) res[1][0]=a48;
  a64=(a64*a22);
  a33=(a33+a37);
  a37=(a12*a35);
  a33=(a33+a37);
  a37=(a14*a33);
  a37=(a64+a37);
  if (res[1]!=0) res[1][1]=a37;
  a37=(a02*a14);
  a37=(a37+a64);
  a64=(a12*a35);
  a64=(a64*a14);
  a37=(a37+a64);
  if (res[1]!=0) res[1][2]=a37;
  a37=arg[2]? arg[2][5] : 0;
  a64=arg[2]? arg[2][14] : 0;
  a37=(a37+a64);
  a02=(a02*a35);
  a37=(a37+a02);
  a35=(a35*a33);
  a37=(a37+a35);
  if (res[1]!=0) res[1][3]=a37;
  if (res[2]!=0) res[2][0]=a34;
  if (res[2]!=0) res[2][1]=a15;
  a62=(a62*a03);
  a41=(a41*a04);
  a62=(a62+a41);
  a43=(a43*a03);
  a62=(a62+a43);
  a54=(a54*a04);
  a62=(a62+a54);
  a54=(a00*a03);
  a62=(a62-a54);
  a19=(a19-a20);
  a12=(a12*a19);
  a19=(a16*a04);
  a20=(a03*a18);
  a19=(a19-a20);
  a19=(a12*a19);
  a62=(a62-a19);
  a24=(a24+a25);
  a17=(a17*a24);
  a24=(a03*a16);
  a25=(a04*a18);
  a24=(a24+a25);
  a24=(a17*a24);
  a62=(a62-a24);
  a08=(a01*a08);
  a08=(a08*a03);
  a62=(a62+a08);
  a08=(a06*a10);
  a08=(a08*a03);
  a62=(a62+a08);
  a09=(a01*a09);
  a11=(a11*a04);
  a13=(a13*a03);
  a11=(a11+a13);
  a09=(a09*a11);
  a62=(a62-a09);
  a09=(a52*a40);
  a09=(a09*a49);
  a09=(a09*a46);
  a09=(a09*a03);
  a62=(a62-a09);
  a09=(a52*a40);
  a09=(a09*a44);
  a09=(a09*a46);
  a09=(a09*a04);
  a62=(a62+a09);
  a09=(a01*a59);
  a09=(a09*a32);
  a09=(a09*a42);
  a09=(a09*a03);
  a62=(a62+a09);
  a01=(a01*a59);
  a01=(a01*a32);
  a01=(a01*a31);
  a01=(a01*a04);
  a62=(a62-a01);
  if (res[3]!=0) res[3][0]=a62;
  a04=(a62*a04);
  if (res[4]!=0) res[4][0]=a04;
  a62=(a62*a03);
  if (res[4]!=0) res[4][1]=a62;
  a62=(a12*a16);
  a03=(a17*a18);
  a62=(a62+a03);
  a03=(a47*a40);
  a03=(a03*a49);
  a62=(a62+a03);
  a03=(a61*a58);
  a03=(a03*a63);
  a62=(a62+a03);
  a03=(a07*a40);
  a03=(a03*a44);
  a03=(a03*a45);
  a62=(a62-a03);
  a03=(a50*a51);
  a03=(a03*a58);
  a03=(a03*a60);
  a62=(a62-a03);
  a03=(a52*a40);
  a03=(a03*a44);
  a03=(a03*a46);
  a62=(a62-a03);
  if (res[5]!=0) res[5][0]=a62;
  a17=(a17*a16);
  a00=(a00+a17);
  a06=(a06*a10);
  a00=(a00-a06);
  a12=(a12*a18);
  a00=(a00-a12);
  a47=(a47*a40);
  a47=(a47*a38);
  a00=(a00-a47);
  a61=(a61*a58);
  a61=(a61*a57);
  a00=(a00-a61);
  a07=(a07*a40);
  a07=(a07*a49);
  a07=(a07*a45);
  a00=(a00+a07);
  a50=(a50*a51);
  a50=(a50*a58);
  a50=(a50*a63);
  a00=(a00+a50);
  a52=(a52*a40);
  a52=(a52*a49);
  a52=(a52*a46);
  a00=(a00+a52);
  if (res[5]!=0) res[5][1]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_statics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_statics_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_statics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_statics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_statics_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_statics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_statics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_statics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "r";
    case 1: return "E";
    case 2: return "y";
    case 3: return "T";
    case 4: return "F_tow";
    case 5: return "F_vehicle";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_statics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_statics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s1;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tuv_n1_statics_jac:(x[4],u[2],p[40])->(dr_dx[2x4,4nz],dr_du[2x2],dy_dx[2x4,3nz]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146;
  a000=arg[2]? arg[2][9] : 0;
  a001=arg[2]? arg[2][0] : 0;
  a002=(a000*a001);
  a003=arg[0]? arg[0][0] : 0;
  a004=cos(a003);
  a002=(a002*a004);
  a005=casadi_sq(a001);
  a006=arg[2]? arg[2][31] : 0;
  a007=arg[2]? arg[2][1] : 0;
  a008=(a006*a007);
  a009=arg[2]? arg[2][3] : 0;
  a008=(a008-a009);
  a008=(a005*a008);
  a008=(a008*a004);
  a002=(a002-a008);
  a008=(a001*a006);
  a009=arg[2]? arg[2][4] : 0;
  a008=(a008*a009);
  a008=(a008*a004);
  a002=(a002-a008);
  a008=arg[2]? arg[2][34] : 0;
  a010=arg[0]? arg[0][1] : 0;
  a011=cos(a010);
  a012=(a008*a011);
  a013=arg[2]? arg[2][39] : 0;
  a014=sin(a010);
  a015=(a013*a014);
  a012=(a012-a015);
  a015=arg[2]? arg[2][10] : 0;
  a015=(a015+a009);
  a016=(a001*a004);
  a016=(a014*a016);
  a017=sin(a003);
  a018=(a001*a017);
  a018=(a011*a018);
  a016=(a016-a018);
  a016=(a015*a016);
  a016=(a012*a016);
  a018=arg[2]? arg[2][2] : 0;
  a018=(a018+a007);
  a018=(a001*a018);
  a007=(a001*a008);
  a007=(a007*a017);
  a019=(a001*a013);
  a019=(a019*a004);
  a007=(a007+a019);
  a018=(a018*a007);
  a016=(a016-a018);
  a018=(a008*a014);
  a007=(a013*a011);
  a018=(a018+a007);
  a007=arg[2]? arg[2][12] : 0;
  a007=(a007+a009);
  a019=(a001*a017);
  a019=(a014*a019);
  a020=(a001*a011);
  a021=(a020*a004);
  a019=(a019+a021);
  a019=(a007*a019);
  a019=(a018*a019);
  a016=(a016-a019);
  a002=(a002-a016);
  a016=cos(a003);
  a019=arg[2]? arg[2][25] : 0;
  a021=arg[1]? arg[1][0] : 0;
  a019=(a019+a021);
  a021=arg[2]? arg[2][38] : 0;
  a022=(a021*a011);
  a023=arg[2]? arg[2][33] : 0;
  a024=arg[2]? arg[2][35] : 0;
  a025=(a023-a024);
  a026=arg[2]? arg[2][36] : 0;
  a027=arg[2]? arg[2][37] : 0;
  a028=(a001*a016);
  a029=(a027+a028);
  a030=arg[2]? arg[2][15] : 0;
  a031=(a030*a011);
  a029=(a029+a031);
  a029=(a026*a029);
  a025=(a025-a029);
  a029=(a025*a014);
  a029=(a022+a029);
  a032=(a025*a011);
  a033=(a021*a014);
  a032=(a032-a033);
  a034=(a029/a032);
  a035=atan(a034);
  a019=(a019+a035);
  a036=1.;
  a037=casadi_sq(a029);
  a038=casadi_sq(a032);
  a039=(a037/a038);
  a040=(a036+a039);
  a040=sqrt(a040);
  a041=(1./a040);
  a042=(a041/a032);
  a043=(a042*a029);
  a044=(a043*a011);
  a045=(a014/a040);
  a044=(a044-a045);
  a046=arg[2]? arg[2][24] : 0;
  a047=(2.*a029);
  a048=(a001*a017);
  a049=(a026*a048);
  a050=(a014*a049);
  a051=(a047*a050);
  a052=(2.*a032);
  a049=(a011*a049);
  a053=(a052*a049);
  a053=(a051+a053);
  a054=(a046*a053);
  a054=(a044*a054);
  a055=casadi_sq(a032);
  a037=(a037+a055);
  a055=(a046*a037);
  a056=(a042*a050);
  a057=(a041/a040);
  a051=(a051/a038);
  a039=(a039/a038);
  a058=(2.*a032);
  a059=(a058*a049);
  a059=(a039*a059);
  a051=(a051-a059);
  a059=(2.*a040);
  a051=(a051/a059);
  a060=(a057*a051);
  a061=(a060/a032);
  a062=(a042/a032);
  a063=(a062*a049);
  a061=(a061+a063);
  a061=(a029*a061);
  a056=(a056-a061);
  a056=(a011*a056);
  a045=(a045/a040);
  a061=(a045*a051);
  a056=(a056+a061);
  a061=(a055*a056);
  a054=(a054+a061);
  a054=(a019*a054);
  a061=(a055*a044);
  a063=(a050/a032);
  a064=(a034/a032);
  a065=(a064*a049);
  a063=(a063-a065);
  a034=casadi_sq(a034);
  a034=(a036+a034);
  a063=(a063/a034);
  a065=(a061*a063);
  a054=(a054+a065);
  a065=(a011/a040);
  a066=(a041/a032);
  a067=(a066*a029);
  a068=(a067*a014);
  a068=(a065+a068);
  a069=arg[2]? arg[2][22] : 0;
  a070=(2.*a019);
  a071=(a070*a063);
  a071=(a069*a071);
  a072=(a037*a071);
  a073=arg[2]? arg[2][23] : 0;
  a074=casadi_sq(a019);
  a074=(a069*a074);
  a073=(a073+a074);
  a074=(a073*a053);
  a072=(a072+a074);
  a072=(a068*a072);
  a074=(a073*a037);
  a075=(a066*a050);
  a076=(a060/a032);
  a077=(a066/a032);
  a078=(a077*a049);
  a076=(a076+a078);
  a076=(a029*a076);
  a075=(a075-a076);
  a075=(a014*a075);
  a065=(a065/a040);
  a076=(a065*a051);
  a075=(a075-a076);
  a076=(a074*a075);
  a072=(a072+a076);
  a054=(a054-a072);
  a072=(a001*a054);
  a072=(a016*a072);
  a076=(a061*a019);
  a078=(a074*a068);
  a076=(a076-a078);
  a078=(a001*a076);
  a078=(a078*a017);
  a072=(a072-a078);
  a078=(a021*a011);
  a079=(a023-a024);
  a080=(a027+a028);
  a081=arg[2]? arg[2][16] : 0;
  a082=(a081*a014);
  a080=(a080+a082);
  a080=(a080+a031);
  a080=(a026*a080);
  a079=(a079-a080);
  a080=(a079*a014);
  a078=(a078+a080);
  a080=casadi_sq(a078);
  a083=(a079*a011);
  a084=(a021*a014);
  a083=(a083-a084);
  a084=casadi_sq(a083);
  a085=(a080/a084);
  a086=(a036+a085);
  a086=sqrt(a086);
  a087=(1./a086);
  a088=(a087/a083);
  a089=(a088*a078);
  a090=(a089*a011);
  a091=(a014/a086);
  a090=(a090-a091);
  a092=casadi_sq(a083);
  a080=(a080+a092);
  a092=arg[2]? arg[2][28] : 0;
  a093=(a026*a048);
  a094=(a014*a093);
  a095=(a094/a083);
  a096=(a078/a083);
  a097=(a096/a083);
  a093=(a011*a093);
  a098=(a097*a093);
  a095=(a095-a098);
  a098=casadi_sq(a096);
  a098=(a036+a098);
  a095=(a095/a098);
  a099=(a092*a095);
  a099=(a080*a099);
  a100=arg[1]? arg[1][1] : 0;
  a096=atan(a096);
  a100=(a100+a096);
  a096=(a092*a100);
  a101=(2.*a078);
  a102=(a101*a094);
  a103=(2.*a083);
  a104=(a103*a093);
  a104=(a102+a104);
  a105=(a096*a104);
  a099=(a099+a105);
  a099=(a090*a099);
  a105=(a096*a080);
  a106=(a088*a094);
  a107=(a087/a086);
  a102=(a102/a084);
  a085=(a085/a084);
  a108=(2.*a083);
  a109=(a108*a093);
  a109=(a085*a109);
  a102=(a102-a109);
  a109=(2.*a086);
  a102=(a102/a109);
  a110=(a107*a102);
  a111=(a110/a083);
  a112=(a088/a083);
  a113=(a112*a093);
  a111=(a111+a113);
  a111=(a078*a111);
  a106=(a106-a111);
  a106=(a011*a106);
  a091=(a091/a086);
  a111=(a091*a102);
  a106=(a106+a111);
  a106=(a105*a106);
  a099=(a099+a106);
  a106=(a011/a086);
  a111=(a087/a083);
  a113=(a111*a078);
  a114=(a113*a014);
  a114=(a106+a114);
  a115=arg[2]? arg[2][26] : 0;
  a116=(2.*a100);
  a117=(a116*a095);
  a117=(a115*a117);
  a118=(a080*a117);
  a119=arg[2]? arg[2][27] : 0;
  a120=casadi_sq(a100);
  a120=(a115*a120);
  a119=(a119+a120);
  a120=(a119*a104);
  a118=(a118+a120);
  a118=(a114*a118);
  a120=(a119*a080);
  a121=(a111*a094);
  a122=(a110/a083);
  a123=(a111/a083);
  a124=(a123*a093);
  a122=(a122+a124);
  a122=(a078*a122);
  a121=(a121-a122);
  a121=(a014*a121);
  a106=(a106/a086);
  a122=(a106*a102);
  a121=(a121-a122);
  a122=(a120*a121);
  a118=(a118+a122);
  a099=(a099-a118);
  a118=(a001*a099);
  a118=(a016*a118);
  a122=(a105*a090);
  a124=(a120*a114);
  a122=(a122-a124);
  a124=(a001*a122);
  a124=(a124*a017);
  a118=(a118-a124);
  a072=(a072+a118);
  a118=sin(a003);
  a124=(a014/a040);
  a041=(a041/a032);
  a125=(a041*a029);
  a126=(a125*a011);
  a126=(a124-a126);
  a071=(a037*a071);
  a127=(a073*a053);
  a071=(a071+a127);
  a071=(a126*a071);
  a127=(a073*a037);
  a124=(a124/a040);
  a051=(a124*a051);
  a050=(a041*a050);
  a060=(a060/a032);
  a128=(a041/a032);
  a049=(a128*a049);
  a060=(a060+a049);
  a060=(a029*a060);
  a050=(a050-a060);
  a050=(a011*a050);
  a051=(a051+a050);
  a051=(a127*a051);
  a071=(a071-a051);
  a051=(a046*a053);
  a051=(a068*a051);
  a050=(a046*a037);
  a060=(a050*a075);
  a051=(a051+a060);
  a051=(a019*a051);
  a060=(a050*a068);
  a049=(a060*a063);
  a051=(a051+a049);
  a071=(a071-a051);
  a051=(a001*a071);
  a051=(a118*a051);
  a049=(a127*a126);
  a129=(a060*a019);
  a049=(a049-a129);
  a129=(a001*a049);
  a129=(a129*a004);
  a051=(a051+a129);
  a072=(a072-a051);
  a051=(a014/a086);
  a087=(a087/a083);
  a129=(a087*a078);
  a130=(a129*a011);
  a130=(a051-a130);
  a117=(a080*a117);
  a131=(a119*a104);
  a117=(a117+a131);
  a117=(a130*a117);
  a131=(a119*a080);
  a051=(a051/a086);
  a102=(a051*a102);
  a094=(a087*a094);
  a110=(a110/a083);
  a132=(a087/a083);
  a093=(a132*a093);
  a110=(a110+a093);
  a110=(a078*a110);
  a094=(a094-a110);
  a094=(a011*a094);
  a102=(a102+a094);
  a102=(a131*a102);
  a117=(a117-a102);
  a095=(a092*a095);
  a095=(a080*a095);
  a102=(a092*a100);
  a104=(a102*a104);
  a095=(a095+a104);
  a095=(a114*a095);
  a104=(a102*a080);
  a121=(a104*a121);
  a095=(a095+a121);
  a117=(a117-a095);
  a095=(a001*a117);
  a095=(a118*a095);
  a121=(a131*a130);
  a094=(a104*a114);
  a121=(a121-a094);
  a094=(a001*a121);
  a094=(a094*a004);
  a095=(a095+a094);
  a072=(a072-a095);
  a095=(a021*a016);
  a094=(a023-a024);
  a027=(a027+a028);
  a027=(a026*a027);
  a094=(a094-a027);
  a027=(a094*a118);
  a095=(a095+a027);
  a027=casadi_sq(a095);
  a028=(a094*a016);
  a110=(a021*a118);
  a028=(a028-a110);
  a110=casadi_sq(a028);
  a093=(a027/a110);
  a133=(a036+a093);
  a133=sqrt(a133);
  a134=(a016/a133);
  a135=(1./a133);
  a136=(a135/a028);
  a137=(a136*a095);
  a138=(a137*a118);
  a138=(a134+a138);
  a139=casadi_sq(a028);
  a027=(a027+a139);
  a139=arg[2]? arg[2][17] : 0;
  a140=(a095/a028);
  a141=atan(a140);
  a142=(2.*a141);
  a048=(a026*a048);
  a143=(a118*a048);
  a144=(a094*a004);
  a143=(a143+a144);
  a144=(a021*a017);
  a143=(a143-a144);
  a144=(a143/a028);
  a145=(a140/a028);
  a048=(a016*a048);
  a094=(a094*a017);
  a048=(a048-a094);
  a094=(a021*a004);
  a048=(a048-a094);
  a145=(a145*a048);
  a144=(a144-a145);
  a140=casadi_sq(a140);
  a140=(a036+a140);
  a144=(a144/a140);
  a142=(a142*a144);
  a142=(a139*a142);
  a144=(a005*a142);
  a144=(a027*a144);
  a140=arg[2]? arg[2][18] : 0;
  a141=casadi_sq(a141);
  a139=(a139*a141);
  a140=(a140+a139);
  a139=(a005*a140);
  a141=(2.*a095);
  a141=(a141*a143);
  a145=(2.*a028);
  a145=(a145*a048);
  a145=(a141+a145);
  a094=(a139*a145);
  a144=(a144+a094);
  a144=(a138*a144);
  a139=(a139*a027);
  a094=(a136*a143);
  a146=(a135/a133);
  a141=(a141/a110);
  a093=(a093/a110);
  a110=(2.*a028);
  a110=(a110*a048);
  a093=(a093*a110);
  a141=(a141-a093);
  a093=(2.*a133);
  a141=(a141/a093);
  a146=(a146*a141);
  a093=(a146/a028);
  a136=(a136/a028);
  a136=(a136*a048);
  a093=(a093+a136);
  a093=(a095*a093);
  a094=(a094-a093);
  a094=(a118*a094);
  a137=(a137*a004);
  a094=(a094+a137);
  a137=(a017/a133);
  a134=(a134/a133);
  a134=(a134*a141);
  a137=(a137+a134);
  a094=(a094-a137);
  a094=(a139*a094);
  a144=(a144+a094);
  a144=(a016*a144);
  a139=(a139*a138);
  a139=(a139*a017);
  a144=(a144-a139);
  a072=(a072-a144);
  a144=(a118/a133);
  a135=(a135/a028);
  a139=(a135*a095);
  a138=(a139*a016);
  a138=(a144-a138);
  a142=(a005*a142);
  a142=(a027*a142);
  a005=(a005*a140);
  a145=(a005*a145);
  a142=(a142+a145);
  a142=(a138*a142);
  a005=(a005*a027);
  a027=(a004/a133);
  a144=(a144/a133);
  a144=(a144*a141);
  a027=(a027-a144);
  a143=(a135*a143);
  a146=(a146/a028);
  a135=(a135/a028);
  a135=(a135*a048);
  a146=(a146+a135);
  a095=(a095*a146);
  a143=(a143-a095);
  a143=(a016*a143);
  a139=(a139*a017);
  a143=(a143-a139);
  a027=(a027-a143);
  a027=(a005*a027);
  a142=(a142+a027);
  a142=(a118*a142);
  a005=(a005*a138);
  a005=(a005*a004);
  a142=(a142+a005);
  a072=(a072-a142);
  a142=arg[2]? arg[2][29] : 0;
  a005=(a142*a001);
  a138=(a005*a053);
  a138=(a044*a138);
  a027=(a005*a037);
  a143=(a027*a056);
  a138=(a138+a143);
  a138=(a035*a138);
  a143=(a027*a044);
  a139=(a143*a063);
  a138=(a138+a139);
  a138=(a016*a138);
  a139=(a143*a035);
  a139=(a139*a017);
  a138=(a138-a139);
  a072=(a072+a138);
  a138=(a142*a001);
  a139=(a138*a053);
  a139=(a068*a139);
  a017=(a138*a037);
  a095=(a017*a075);
  a139=(a139+a095);
  a139=(a035*a139);
  a095=(a017*a068);
  a146=(a095*a063);
  a139=(a139+a146);
  a139=(a118*a139);
  a146=(a095*a035);
  a146=(a146*a004);
  a139=(a139+a146);
  a072=(a072+a139);
  a002=(a002+a072);
  if (res[0]!=0) res[0][0]=a002;
  a002=(a081*a011);
  a072=(a030*a014);
  a002=(a002-a072);
  a117=(a002*a117);
  a082=(a082+a031);
  a099=(a082*a099);
  a117=(a117+a099);
  a054=(a030*a054);
  a054=(a011*a054);
  a117=(a117+a054);
  a071=(a030*a071);
  a071=(a014*a071);
  a117=(a117-a071);
  a071=arg[2]? arg[2][30] : 0;
  a054=(a071*a014);
  a031=(a031-a054);
  a054=(a142*a053);
  a054=(a031*a054);
  a054=(a044*a054);
  a099=(a142*a037);
  a139=(a099*a031);
  a056=(a139*a056);
  a054=(a054+a056);
  a054=(a035*a054);
  a056=(a139*a044);
  a146=(a056*a063);
  a054=(a054+a146);
  a117=(a117+a054);
  a054=(a071*a011);
  a054=(a054+a072);
  a053=(a142*a053);
  a053=(a054*a053);
  a053=(a068*a053);
  a072=(a142*a037);
  a146=(a072*a054);
  a075=(a146*a075);
  a053=(a053+a075);
  a053=(a035*a053);
  a075=(a146*a068);
  a063=(a075*a063);
  a053=(a053+a063);
  a117=(a117+a053);
  if (res[0]!=0) res[0][1]=a117;
  a117=sin(a010);
  a053=(a030*a117);
  a063=(a026*a053);
  a004=(a014*a063);
  a135=cos(a010);
  a048=(a025*a135);
  a004=(a004+a048);
  a048=(a021*a117);
  a004=(a004-a048);
  a047=(a047*a004);
  a063=(a011*a063);
  a025=(a025*a117);
  a063=(a063-a025);
  a025=(a021*a135);
  a063=(a063-a025);
  a052=(a052*a063);
  a052=(a047+a052);
  a028=(a046*a052);
  a028=(a044*a028);
  a042=(a042*a004);
  a047=(a047/a038);
  a058=(a058*a063);
  a039=(a039*a058);
  a047=(a047-a039);
  a047=(a047/a059);
  a057=(a057*a047);
  a059=(a057/a032);
  a062=(a062*a063);
  a059=(a059+a062);
  a059=(a029*a059);
  a042=(a042-a059);
  a042=(a011*a042);
  a043=(a043*a117);
  a042=(a042-a043);
  a043=(a135/a040);
  a045=(a045*a047);
  a043=(a043-a045);
  a042=(a042-a043);
  a055=(a055*a042);
  a028=(a028+a055);
  a028=(a019*a028);
  a055=(a004/a032);
  a064=(a064*a063);
  a055=(a055-a064);
  a055=(a055/a034);
  a034=(a061*a055);
  a028=(a028+a034);
  a070=(a070*a055);
  a070=(a069*a070);
  a034=(a037*a070);
  a064=(a073*a052);
  a034=(a034+a064);
  a034=(a068*a034);
  a066=(a066*a004);
  a064=(a057/a032);
  a077=(a077*a063);
  a064=(a064+a077);
  a064=(a029*a064);
  a066=(a066-a064);
  a066=(a014*a066);
  a067=(a067*a135);
  a066=(a066+a067);
  a067=(a117/a040);
  a065=(a065*a047);
  a067=(a067+a065);
  a066=(a066-a067);
  a074=(a074*a066);
  a034=(a034+a074);
  a028=(a028-a034);
  a034=(a001*a028);
  a034=(a016*a034);
  a074=(a079*a135);
  a067=(a081*a135);
  a065=(a067-a053);
  a026=(a026*a065);
  a065=(a014*a026);
  a074=(a074-a065);
  a065=(a021*a117);
  a074=(a074-a065);
  a065=(a074/a083);
  a026=(a011*a026);
  a079=(a079*a117);
  a026=(a026+a079);
  a079=(a021*a135);
  a026=(a026+a079);
  a097=(a097*a026);
  a065=(a065+a097);
  a065=(a065/a098);
  a098=(a092*a065);
  a098=(a080*a098);
  a101=(a101*a074);
  a103=(a103*a026);
  a103=(a101-a103);
  a096=(a096*a103);
  a098=(a098+a096);
  a098=(a090*a098);
  a112=(a112*a026);
  a101=(a101/a084);
  a108=(a108*a026);
  a085=(a085*a108);
  a101=(a101+a085);
  a101=(a101/a109);
  a107=(a107*a101);
  a109=(a107/a083);
  a112=(a112-a109);
  a112=(a078*a112);
  a088=(a088*a074);
  a112=(a112+a088);
  a112=(a011*a112);
  a089=(a089*a117);
  a112=(a112-a089);
  a089=(a135/a086);
  a091=(a091*a101);
  a089=(a089-a091);
  a112=(a112-a089);
  a105=(a105*a112);
  a098=(a098+a105);
  a116=(a116*a065);
  a116=(a115*a116);
  a105=(a080*a116);
  a112=(a119*a103);
  a105=(a105+a112);
  a105=(a114*a105);
  a123=(a123*a026);
  a112=(a107/a083);
  a123=(a123-a112);
  a123=(a078*a123);
  a111=(a111*a074);
  a123=(a123+a111);
  a123=(a014*a123);
  a113=(a113*a135);
  a123=(a123+a113);
  a113=(a117/a086);
  a106=(a106*a101);
  a113=(a113+a106);
  a123=(a123-a113);
  a120=(a120*a123);
  a105=(a105+a120);
  a098=(a098-a105);
  a105=(a001*a098);
  a105=(a016*a105);
  a034=(a034+a105);
  a070=(a037*a070);
  a073=(a073*a052);
  a070=(a070+a073);
  a070=(a126*a070);
  a040=(a135/a040);
  a124=(a124*a047);
  a040=(a040-a124);
  a041=(a041*a004);
  a057=(a057/a032);
  a128=(a128*a063);
  a057=(a057+a128);
  a029=(a029*a057);
  a041=(a041-a029);
  a041=(a011*a041);
  a125=(a125*a117);
  a041=(a041-a125);
  a040=(a040-a041);
  a127=(a127*a040);
  a070=(a070+a127);
  a046=(a046*a052);
  a046=(a068*a046);
  a050=(a050*a066);
  a046=(a046+a050);
  a046=(a019*a046);
  a050=(a060*a055);
  a046=(a046+a050);
  a070=(a070-a046);
  a046=(a001*a070);
  a046=(a118*a046);
  a034=(a034-a046);
  a116=(a080*a116);
  a119=(a119*a103);
  a116=(a116+a119);
  a116=(a130*a116);
  a086=(a135/a086);
  a051=(a051*a101);
  a086=(a086-a051);
  a132=(a132*a026);
  a107=(a107/a083);
  a132=(a132-a107);
  a078=(a078*a132);
  a087=(a087*a074);
  a078=(a078+a087);
  a078=(a011*a078);
  a129=(a129*a117);
  a078=(a078-a129);
  a086=(a086-a078);
  a131=(a131*a086);
  a116=(a116+a131);
  a065=(a092*a065);
  a065=(a080*a065);
  a102=(a102*a103);
  a065=(a065+a102);
  a065=(a114*a065);
  a104=(a104*a123);
  a065=(a065+a104);
  a116=(a116-a065);
  a065=(a001*a116);
  a065=(a118*a065);
  a034=(a034-a065);
  a005=(a005*a052);
  a005=(a044*a005);
  a027=(a027*a042);
  a005=(a005+a027);
  a005=(a035*a005);
  a143=(a143*a055);
  a005=(a005+a143);
  a005=(a016*a005);
  a034=(a034+a005);
  a138=(a138*a052);
  a138=(a068*a138);
  a017=(a017*a066);
  a138=(a138+a017);
  a138=(a035*a138);
  a095=(a095*a055);
  a138=(a138+a095);
  a138=(a118*a138);
  a034=(a034+a138);
  a138=(a001*a118);
  a095=(a138*a135);
  a017=(a001*a016);
  a005=(a017*a117);
  a095=(a095-a005);
  a095=(a015*a095);
  a012=(a012*a095);
  a017=(a017*a011);
  a138=(a138*a014);
  a017=(a017+a138);
  a017=(a015*a017);
  a138=(a008*a117);
  a095=(a013*a135);
  a138=(a138+a095);
  a017=(a017*a138);
  a012=(a012-a017);
  a017=(a001*a016);
  a095=(a017*a135);
  a005=(a001*a117);
  a005=(a118*a005);
  a095=(a095+a005);
  a095=(a007*a095);
  a018=(a018*a095);
  a017=(a017*a014);
  a020=(a020*a118);
  a017=(a017-a020);
  a017=(a007*a017);
  a008=(a008*a135);
  a013=(a013*a117);
  a008=(a008-a013);
  a017=(a017*a008);
  a018=(a018+a017);
  a012=(a012+a018);
  a034=(a034-a012);
  if (res[0]!=0) res[0][2]=a034;
  a034=(a030*a135);
  a012=arg[2]? arg[2][8] : 0;
  a012=(a012*a117);
  a012=(a034-a012);
  a000=(a000*a012);
  a006=(a006*a009);
  a012=arg[2]? arg[2][6] : 0;
  a018=(a012*a117);
  a034=(a034-a018);
  a018=arg[2]? arg[2][7] : 0;
  a017=(a018*a135);
  a034=(a034+a017);
  a006=(a006*a034);
  a000=(a000-a006);
  a006=arg[2]? arg[2][13] : 0;
  a012=(a009*a012);
  a006=(a006-a012);
  a006=(a006*a008);
  a008=arg[2]? arg[2][11] : 0;
  a009=(a009*a018);
  a008=(a008+a009);
  a008=(a008*a138);
  a006=(a006-a008);
  a023=(a023-a024);
  a024=(a023*a011);
  a008=(a024-a033);
  a008=(a015*a008);
  a009=(a023*a135);
  a018=(a021*a117);
  a009=(a009-a018);
  a008=(a008*a009);
  a021=(a021*a011);
  a009=(a023*a014);
  a021=(a021+a009);
  a009=(a023*a117);
  a018=(a009+a025);
  a018=(a015*a018);
  a021=(a021*a018);
  a008=(a008-a021);
  a006=(a006+a008);
  a024=(a024-a033);
  a033=(a023*a135);
  a033=(a033-a048);
  a033=(a007*a033);
  a024=(a024*a033);
  a023=(a023*a014);
  a022=(a022+a023);
  a007=(a007*a022);
  a009=(a009+a025);
  a007=(a007*a009);
  a024=(a024-a007);
  a006=(a006-a024);
  a015=(a015*a030);
  a015=(a015*a138);
  a006=(a006-a015);
  a000=(a000-a006);
  a116=(a002*a116);
  a081=(a081*a117);
  a006=(a030*a135);
  a081=(a081+a006);
  a121=(a121*a081);
  a116=(a116-a121);
  a067=(a067-a053);
  a122=(a122*a067);
  a098=(a082*a098);
  a122=(a122+a098);
  a116=(a116+a122);
  a028=(a030*a028);
  a028=(a011*a028);
  a076=(a030*a076);
  a076=(a076*a117);
  a028=(a028-a076);
  a116=(a116+a028);
  a070=(a030*a070);
  a070=(a014*a070);
  a049=(a030*a049);
  a049=(a049*a135);
  a070=(a070+a049);
  a116=(a116-a070);
  a070=(a142*a052);
  a031=(a031*a070);
  a135=(a071*a135);
  a053=(a053+a135);
  a099=(a099*a053);
  a031=(a031-a099);
  a044=(a044*a031);
  a139=(a139*a042);
  a044=(a044+a139);
  a044=(a035*a044);
  a056=(a056*a055);
  a044=(a044+a056);
  a116=(a116+a044);
  a142=(a142*a052);
  a054=(a054*a142);
  a071=(a071*a117);
  a006=(a006-a071);
  a072=(a072*a006);
  a054=(a054+a072);
  a054=(a068*a054);
  a146=(a146*a066);
  a054=(a054+a146);
  a035=(a035*a054);
  a075=(a075*a055);
  a035=(a035+a075);
  a116=(a116+a035);
  a000=(a000+a116);
  if (res[0]!=0) res[0][3]=a000;
  a019=(2.*a019);
  a069=(a069*a019);
  a019=(a037*a069);
  a068=(a068*a019);
  a061=(a061-a068);
  a068=(a001*a061);
  a068=(a016*a068);
  a037=(a037*a069);
  a126=(a126*a037);
  a126=(a126-a060);
  a060=(a001*a126);
  a060=(a118*a060);
  a068=(a068-a060);
  if (res[1]!=0) res[1][0]=a068;
  a061=(a030*a061);
  a011=(a011*a061);
  a126=(a030*a126);
  a014=(a014*a126);
  a011=(a011-a014);
  if (res[1]!=0) res[1][1]=a011;
  a011=(a080*a092);
  a090=(a090*a011);
  a100=(2.*a100);
  a115=(a115*a100);
  a100=(a080*a115);
  a100=(a114*a100);
  a090=(a090-a100);
  a100=(a001*a090);
  a016=(a016*a100);
  a115=(a080*a115);
  a130=(a130*a115);
  a080=(a080*a092);
  a114=(a114*a080);
  a130=(a130-a114);
  a114=(a001*a130);
  a118=(a118*a114);
  a016=(a016-a118);
  if (res[1]!=0) res[1][2]=a016;
  a002=(a002*a130);
  a082=(a082*a090);
  a002=(a002+a082);
  if (res[1]!=0) res[1][3]=a002;
  a003=sin(a003);
  a001=(a001*a003);
  a001=(-a001);
  if (res[2]!=0) res[2][0]=a001;
  a010=sin(a010);
  a030=(a030*a010);
  a030=(-a030);
  if (res[2]!=0) res[2][1]=a030;
  if (res[2]!=0) res[2][2]=a036;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_jac(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_jac_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tuv_n1_statics_jac_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_statics_jac_incref(void) {
}

CASADI_SYMBOL_EXPORT void tuv_n1_statics_jac_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_statics_jac_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int tuv_n1_statics_jac_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real tuv_n1_statics_jac_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_statics_jac_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tuv_n1_statics_jac_name_out(casadi_int i) {
  switch (i) {
    case 0: return "dr_dx";
    case 1: return "dr_du";
    case 2: return "dy_dx";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_statics_jac_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tuv_n1_statics_jac_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s3;
    case 2: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_jac_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int tuv_n1_statics_jac_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


