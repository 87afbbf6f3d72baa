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
static const casadi_int casadi_s2[3] = {35, 1, 1};
static const casadi_int casadi_s3[3] = {2, 2, 1};
static const casadi_int casadi_s4[3] = {1, 1, 1};
static const casadi_int casadi_s5[10] = 
  {2, 4, 0, 1, 3, 3, 3, 0,
  0, 1};

/* tuv_n1_statics:(x[4],u[2],p[35])->(r[2],E[2x2],y[2],T,F_tow[2],F_vehicle[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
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
  a07=(a07*a12);
  a12=arg[2]? arg[2][10] : 0;
  a12=(a12+a10);
  a13=(a01*a03);
  a14=arg[0]? arg[0][1] : 0;
  a15=cos(a14);
  a13=(a13*a15);
  a16=(a01*a04);
  a17=sin(a14);
  a16=(a16*a17);
  a13=(a13+a16);
  a16=(a12*a13);
  a18=(a11*a15);
  a16=(a16*a18);
  a07=(a07+a16);
  a16=arg[2]? arg[2][12] : 0;
  a16=(a16+a10);
  a19=(a01*a03);
  a19=(a19*a17);
  a20=(a01*a15);
  a20=(a20*a04);
  a19=(a19-a20);
  a20=(a16*a19);
  a21=(a11*a17);
  a20=(a20*a21);
  a07=(a07+a20);
  a02=(a02-a07);
  a07=arg[2]? arg[2][24] : 0;
  a20=arg[2]? arg[2][33] : 0;
  a22=(a20*a17);
  a23=casadi_sq(a22);
  a24=(a20*a15);
  a25=casadi_sq(a24);
  a25=(a23+a25);
  a26=(a07*a25);
  a27=1.;
  a28=casadi_sq(a24);
  a23=(a23/a28);
  a23=(a27+a23);
  a23=sqrt(a23);
  a28=(1./a23);
  a29=(a28/a24);
  a29=(a29*a22);
  a29=(a29*a15);
  a30=(a17/a23);
  a29=(a29-a30);
  a26=(a26*a29);
  a30=arg[2]? arg[2][25] : 0;
  a31=arg[1]? arg[1][0] : 0;
  a30=(a30+a31);
  a31=(a22/a24);
  a31=atan(a31);
  a30=(a30+a31);
  a26=(a26*a30);
  a32=arg[2]? arg[2][23] : 0;
  a33=arg[2]? arg[2][22] : 0;
  a34=casadi_sq(a30);
  a33=(a33*a34);
  a32=(a32+a33);
  a33=(a32*a25);
  a34=(a15/a23);
  a35=(a28/a24);
  a35=(a35*a22);
  a35=(a35*a17);
  a34=(a34+a35);
  a33=(a33*a34);
  a26=(a26-a33);
  a33=(a01*a26);
  a33=(a33*a03);
  a35=arg[2]? arg[2][28] : 0;
  a36=arg[1]? arg[1][1] : 0;
  a37=(a20*a17);
  a38=(a20*a15);
  a39=(a37/a38);
  a39=atan(a39);
  a36=(a36+a39);
  a39=(a35*a36);
  a40=casadi_sq(a37);
  a41=casadi_sq(a38);
  a41=(a40+a41);
  a39=(a39*a41);
  a42=casadi_sq(a38);
  a40=(a40/a42);
  a40=(a27+a40);
  a40=sqrt(a40);
  a42=(1./a40);
  a43=(a42/a38);
  a43=(a43*a37);
  a43=(a43*a15);
  a44=(a17/a40);
  a43=(a43-a44);
  a39=(a39*a43);
  a44=arg[2]? arg[2][27] : 0;
  a45=arg[2]? arg[2][26] : 0;
  a46=casadi_sq(a36);
  a45=(a45*a46);
  a44=(a44+a45);
  a45=(a44*a41);
  a46=(a15/a40);
  a47=(a42/a38);
  a47=(a47*a37);
  a47=(a47*a17);
  a46=(a46+a47);
  a45=(a45*a46);
  a39=(a39-a45);
  a45=(a01*a39);
  a45=(a45*a03);
  a33=(a33+a45);
  a45=(a32*a25);
  a23=(a17/a23);
  a28=(a28/a24);
  a28=(a28*a22);
  a28=(a28*a15);
  a23=(a23-a28);
  a45=(a45*a23);
  a28=(a07*a25);
  a28=(a28*a34);
  a28=(a28*a30);
  a45=(a45-a28);
  a28=(a01*a45);
  a28=(a28*a04);
  a33=(a33-a28);
  a28=(a44*a41);
  a40=(a17/a40);
  a42=(a42/a38);
  a42=(a42*a37);
  a42=(a42*a15);
  a40=(a40-a42);
  a28=(a28*a40);
  a42=(a35*a36);
  a42=(a42*a41);
  a42=(a42*a46);
  a28=(a28-a42);
  a42=(a01*a28);
  a42=(a42*a04);
  a33=(a33-a42);
  a42=arg[2]? arg[2][18] : 0;
  a37=arg[2]? arg[2][17] : 0;
  a38=(a20*a04);
  a47=(a20*a03);
  a48=(a38/a47);
  a48=atan(a48);
  a48=casadi_sq(a48);
  a37=(a37*a48);
  a42=(a42+a37);
  a37=(a05*a42);
  a48=casadi_sq(a47);
  a49=casadi_sq(a38);
  a48=(a48+a49);
  a37=(a37*a48);
  a50=casadi_sq(a47);
  a49=(a49/a50);
  a27=(a27+a49);
  a27=sqrt(a27);
  a49=(a03/a27);
  a50=(1./a27);
  a51=(a50/a47);
  a51=(a51*a38);
  a51=(a51*a04);
  a49=(a49+a51);
  a37=(a37*a49);
  a37=(a37*a03);
  a33=(a33-a37);
  a37=(a05*a42);
  a37=(a37*a48);
  a27=(a04/a27);
  a50=(a50/a47);
  a50=(a50*a38);
  a50=(a50*a03);
  a27=(a27-a50);
  a37=(a37*a27);
  a37=(a37*a04);
  a33=(a33-a37);
  a37=arg[2]? arg[2][29] : 0;
  a50=(a37*a01);
  a50=(a50*a25);
  a50=(a50*a29);
  a50=(a50*a31);
  a50=(a50*a03);
  a33=(a33+a50);
  a50=(a37*a01);
  a50=(a50*a25);
  a50=(a50*a34);
  a50=(a50*a31);
  a50=(a50*a04);
  a33=(a33+a50);
  a02=(a02+a33);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[2]? arg[2][15] : 0;
  a33=(a02*a17);
  a50=arg[2]? arg[2][8] : 0;
  a50=(a50*a15);
  a50=(a33+a50);
  a50=(a00*a50);
  a38=(a06*a10);
  a47=arg[2]? arg[2][6] : 0;
  a51=(a47*a15);
  a33=(a33+a51);
  a51=arg[2]? arg[2][7] : 0;
  a52=(a51*a17);
  a33=(a33+a52);
  a38=(a38*a33);
  a50=(a50-a38);
  a38=arg[2]? arg[2][11] : 0;
  a51=(a10*a51);
  a33=(a38+a51);
  a52=(a33*a18);
  a53=arg[2]? arg[2][13] : 0;
  a47=(a10*a47);
  a53=(a53-a47);
  a47=(a53*a21);
  a52=(a52+a47);
  a47=(a12*a24);
  a20=(a20*a17);
  a47=(a47*a20);
  a52=(a52+a47);
  a22=(a16*a22);
  a22=(a22*a24);
  a52=(a52-a22);
  a22=(a12*a02);
  a22=(a22*a18);
  a52=(a52+a22);
  a50=(a50-a52);
  a52=arg[2]? arg[2][16] : 0;
  a22=(a52*a15);
  a24=(a02*a17);
  a22=(a22-a24);
  a22=(a22*a28);
  a52=(a52*a17);
  a47=(a02*a15);
  a52=(a52+a47);
  a52=(a52*a39);
  a22=(a22+a52);
  a52=(a02*a26);
  a52=(a52*a15);
  a22=(a22+a52);
  a52=(a02*a45);
  a52=(a52*a17);
  a22=(a22-a52);
  a52=(a37*a25);
  a20=arg[2]? arg[2][30] : 0;
  a54=(a20*a17);
  a54=(a47-a54);
  a52=(a52*a54);
  a52=(a52*a29);
  a52=(a52*a31);
  a22=(a22+a52);
  a52=(a37*a25);
  a20=(a20*a15);
  a20=(a20+a24);
  a52=(a52*a20);
  a52=(a52*a34);
  a52=(a52*a31);
  a22=(a22+a52);
  a50=(a50+a22);
  if (res[0]!=0) res[0][1]=a50;
  a50=casadi_sq(a13);
  a50=(a50*a12);
  a22=casadi_sq(a19);
  a22=(a22*a16);
  a50=(a50+a22);
  a22=(a01*a09);
  a22=(a22*a05);
  a50=(a50+a22);
  if (res[1]!=0) res[1][0]=a50;
  a53=(a53*a19);
  a38=(a38+a51);
  a51=(a12*a02);
  a38=(a38+a51);
  a51=(a13*a38);
  a51=(a53+a51);
  if (res[1]!=0) res[1][1]=a51;
  a51=(a33*a13);
  a51=(a51+a53);
  a53=(a12*a02);
  a53=(a53*a13);
  a51=(a51+a53);
  if (res[1]!=0) res[1][2]=a51;
  a51=arg[2]? arg[2][5] : 0;
  a53=arg[2]? arg[2][14] : 0;
  a51=(a51+a53);
  a33=(a33*a02);
  a51=(a51+a33);
  a02=(a02*a38);
  a51=(a51+a02);
  if (res[1]!=0) res[1][3]=a51;
  a51=(a01*a03);
  a51=(a51+a47);
  if (res[2]!=0) res[2][0]=a51;
  if (res[2]!=0) res[2][1]=a14;
  a45=(a45*a03);
  a26=(a26*a04);
  a45=(a45+a26);
  a28=(a28*a03);
  a45=(a45+a28);
  a39=(a39*a04);
  a45=(a45+a39);
  a39=(a00*a03);
  a45=(a45-a39);
  a12=(a12*a18);
  a18=(a15*a04);
  a39=(a03*a17);
  a18=(a18-a39);
  a18=(a12*a18);
  a45=(a45-a18);
  a16=(a16*a21);
  a21=(a03*a15);
  a18=(a04*a17);
  a21=(a21+a18);
  a21=(a16*a21);
  a45=(a45-a21);
  a08=(a01*a08);
  a08=(a08*a03);
  a45=(a45+a08);
  a08=(a06*a10);
  a08=(a08*a03);
  a45=(a45+a08);
  a09=(a01*a09);
  a11=(a11*a04);
  a09=(a09*a11);
  a45=(a45-a09);
  a09=(a37*a25);
  a09=(a09*a34);
  a09=(a09*a31);
  a09=(a09*a03);
  a45=(a45-a09);
  a09=(a37*a25);
  a09=(a09*a29);
  a09=(a09*a31);
  a09=(a09*a04);
  a45=(a45+a09);
  a09=(a01*a42);
  a09=(a09*a48);
  a09=(a09*a27);
  a09=(a09*a03);
  a45=(a45+a09);
  a01=(a01*a42);
  a01=(a01*a48);
  a01=(a01*a49);
  a01=(a01*a04);
  a45=(a45-a01);
  if (res[3]!=0) res[3][0]=a45;
  a04=(a45*a04);
  if (res[4]!=0) res[4][0]=a04;
  a45=(a45*a03);
  if (res[4]!=0) res[4][1]=a45;
  a45=(a12*a15);
  a03=(a16*a17);
  a45=(a45+a03);
  a03=(a32*a25);
  a03=(a03*a34);
  a45=(a45+a03);
  a03=(a44*a41);
  a03=(a03*a46);
  a45=(a45+a03);
  a03=(a07*a25);
  a03=(a03*a29);
  a03=(a03*a30);
  a45=(a45-a03);
  a03=(a35*a36);
  a03=(a03*a41);
  a03=(a03*a43);
  a45=(a45-a03);
  a03=(a37*a25);
  a03=(a03*a29);
  a03=(a03*a31);
  a45=(a45-a03);
  if (res[5]!=0) res[5][0]=a45;
  a16=(a16*a15);
  a00=(a00+a16);
  a06=(a06*a10);
  a00=(a00-a06);
  a12=(a12*a17);
  a00=(a00-a12);
  a32=(a32*a25);
  a32=(a32*a23);
  a00=(a00-a32);
  a44=(a44*a41);
  a44=(a44*a40);
  a00=(a00-a44);
  a07=(a07*a25);
  a07=(a07*a34);
  a07=(a07*a30);
  a00=(a00+a07);
  a35=(a35*a36);
  a35=(a35*a41);
  a35=(a35*a46);
  a00=(a00+a35);
  a37=(a37*a25);
  a37=(a37*a34);
  a37=(a37*a31);
  a00=(a00+a37);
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

/* tuv_n1_statics_jac:(x[4],u[2],p[35])->(dr_dx[2x4,3nz],dr_du[2x2],dy_dx[2x4,3nz]) */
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
  casadi_real a108, a109, a110, a111, a112, a113;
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
  a013=arg[2]? arg[2][10] : 0;
  a013=(a013+a009);
  a014=sin(a010);
  a015=(a001*a004);
  a015=(a014*a015);
  a016=sin(a003);
  a017=(a001*a016);
  a017=(a011*a017);
  a015=(a015-a017);
  a015=(a013*a015);
  a015=(a012*a015);
  a017=arg[2]? arg[2][2] : 0;
  a017=(a017+a007);
  a017=(a001*a017);
  a007=(a001*a008);
  a007=(a007*a016);
  a017=(a017*a007);
  a015=(a015-a017);
  a017=(a008*a014);
  a007=arg[2]? arg[2][12] : 0;
  a007=(a007+a009);
  a018=(a001*a016);
  a018=(a014*a018);
  a019=(a001*a011);
  a020=(a019*a004);
  a018=(a018+a020);
  a018=(a007*a018);
  a018=(a017*a018);
  a015=(a015-a018);
  a002=(a002-a015);
  a015=arg[2]? arg[2][29] : 0;
  a018=(a015*a001);
  a020=arg[2]? arg[2][33] : 0;
  a021=(a020*a014);
  a022=casadi_sq(a021);
  a023=(a020*a011);
  a024=casadi_sq(a023);
  a024=(a022+a024);
  a025=(a018*a024);
  a026=1.;
  a027=casadi_sq(a023);
  a022=(a022/a027);
  a028=(a026+a022);
  a028=sqrt(a028);
  a029=(a011/a028);
  a030=(1./a028);
  a031=(a030/a023);
  a032=(a031*a021);
  a033=(a032*a014);
  a033=(a029+a033);
  a034=(a025*a033);
  a035=(a021/a023);
  a036=atan(a035);
  a037=(a034*a036);
  a037=(a037*a004);
  a038=arg[2]? arg[2][24] : 0;
  a039=(a038*a024);
  a040=(a030/a023);
  a041=(a040*a021);
  a042=(a041*a011);
  a043=(a014/a028);
  a042=(a042-a043);
  a044=(a039*a042);
  a045=arg[2]? arg[2][25] : 0;
  a046=arg[1]? arg[1][0] : 0;
  a045=(a045+a046);
  a045=(a045+a036);
  a046=(a044*a045);
  a047=arg[2]? arg[2][23] : 0;
  a048=arg[2]? arg[2][22] : 0;
  a049=casadi_sq(a045);
  a049=(a048*a049);
  a047=(a047+a049);
  a049=(a047*a024);
  a050=(a049*a033);
  a046=(a046-a050);
  a050=(a001*a046);
  a050=(a050*a016);
  a051=arg[2]? arg[2][28] : 0;
  a052=arg[1]? arg[1][1] : 0;
  a053=(a020*a014);
  a054=(a020*a011);
  a055=(a053/a054);
  a056=atan(a055);
  a052=(a052+a056);
  a056=(a051*a052);
  a057=casadi_sq(a053);
  a058=casadi_sq(a054);
  a058=(a057+a058);
  a059=(a056*a058);
  a060=casadi_sq(a054);
  a057=(a057/a060);
  a061=(a026+a057);
  a061=sqrt(a061);
  a062=(1./a061);
  a063=(a062/a054);
  a064=(a063*a053);
  a065=(a064*a011);
  a066=(a014/a061);
  a065=(a065-a066);
  a067=(a059*a065);
  a068=arg[2]? arg[2][27] : 0;
  a069=arg[2]? arg[2][26] : 0;
  a070=casadi_sq(a052);
  a070=(a069*a070);
  a068=(a068+a070);
  a070=(a068*a058);
  a071=(a011/a061);
  a072=(a062/a054);
  a073=(a072*a053);
  a074=(a073*a014);
  a074=(a071+a074);
  a075=(a070*a074);
  a067=(a067-a075);
  a075=(a001*a067);
  a075=(a075*a016);
  a050=(a050+a075);
  a075=(a047*a024);
  a076=(a014/a028);
  a077=(a030/a023);
  a078=(a077*a021);
  a079=(a078*a011);
  a079=(a076-a079);
  a080=(a075*a079);
  a081=(a038*a024);
  a082=(a081*a033);
  a083=(a082*a045);
  a080=(a080-a083);
  a083=(a001*a080);
  a083=(a083*a004);
  a050=(a050+a083);
  a083=(a068*a058);
  a084=(a014/a061);
  a085=(a062/a054);
  a086=(a085*a053);
  a087=(a086*a011);
  a087=(a084-a087);
  a088=(a083*a087);
  a089=(a051*a052);
  a090=(a089*a058);
  a091=(a090*a074);
  a088=(a088-a091);
  a091=(a001*a088);
  a091=(a091*a004);
  a050=(a050+a091);
  a091=cos(a003);
  a092=sin(a003);
  a093=(a020*a092);
  a094=casadi_sq(a093);
  a095=(a020*a091);
  a096=casadi_sq(a095);
  a097=(a094/a096);
  a098=(a026+a097);
  a098=sqrt(a098);
  a099=(a091/a098);
  a100=(1./a098);
  a101=(a100/a095);
  a102=(a101*a093);
  a103=(a102*a092);
  a103=(a099+a103);
  a104=casadi_sq(a095);
  a104=(a104+a094);
  a094=arg[2]? arg[2][17] : 0;
  a105=(a093/a095);
  a106=atan(a105);
  a107=(2.*a106);
  a108=(a020*a004);
  a109=(a108/a095);
  a110=(a105/a095);
  a111=(a020*a016);
  a110=(a110*a111);
  a109=(a109+a110);
  a105=casadi_sq(a105);
  a105=(a026+a105);
  a109=(a109/a105);
  a107=(a107*a109);
  a107=(a094*a107);
  a109=(a005*a107);
  a109=(a104*a109);
  a105=arg[2]? arg[2][18] : 0;
  a106=casadi_sq(a106);
  a094=(a094*a106);
  a105=(a105+a094);
  a094=(a005*a105);
  a106=(2.*a093);
  a106=(a106*a108);
  a110=(2.*a095);
  a110=(a110*a111);
  a110=(a106-a110);
  a112=(a094*a110);
  a109=(a109+a112);
  a109=(a103*a109);
  a094=(a094*a104);
  a112=(a101/a095);
  a112=(a112*a111);
  a113=(a100/a098);
  a106=(a106/a096);
  a097=(a097/a096);
  a096=(2.*a095);
  a096=(a096*a111);
  a097=(a097*a096);
  a106=(a106+a097);
  a097=(2.*a098);
  a106=(a106/a097);
  a113=(a113*a106);
  a097=(a113/a095);
  a112=(a112-a097);
  a112=(a093*a112);
  a101=(a101*a108);
  a112=(a112+a101);
  a112=(a092*a112);
  a102=(a102*a004);
  a112=(a112+a102);
  a102=(a016/a098);
  a099=(a099/a098);
  a099=(a099*a106);
  a102=(a102+a099);
  a112=(a112-a102);
  a112=(a094*a112);
  a109=(a109+a112);
  a109=(a091*a109);
  a094=(a094*a103);
  a094=(a094*a016);
  a109=(a109-a094);
  a050=(a050+a109);
  a109=(a092/a098);
  a100=(a100/a095);
  a094=(a100*a093);
  a103=(a094*a091);
  a103=(a109-a103);
  a107=(a005*a107);
  a107=(a104*a107);
  a005=(a005*a105);
  a110=(a005*a110);
  a107=(a107+a110);
  a107=(a103*a107);
  a005=(a005*a104);
  a104=(a004/a098);
  a109=(a109/a098);
  a109=(a109*a106);
  a104=(a104-a109);
  a109=(a100/a095);
  a109=(a109*a111);
  a113=(a113/a095);
  a109=(a109-a113);
  a093=(a093*a109);
  a100=(a100*a108);
  a093=(a093+a100);
  a093=(a091*a093);
  a094=(a094*a016);
  a093=(a093-a094);
  a104=(a104-a093);
  a104=(a005*a104);
  a107=(a107+a104);
  a107=(a092*a107);
  a005=(a005*a103);
  a005=(a005*a004);
  a107=(a107+a005);
  a050=(a050+a107);
  a107=(a015*a001);
  a005=(a107*a024);
  a004=(a005*a042);
  a103=(a004*a036);
  a103=(a103*a016);
  a050=(a050+a103);
  a037=(a037-a050);
  a002=(a002+a037);
  if (res[0]!=0) res[0][0]=a002;
  a002=(2.*a021);
  a037=cos(a010);
  a050=(a020*a037);
  a002=(a002*a050);
  a103=(2.*a023);
  a016=sin(a010);
  a104=(a020*a016);
  a103=(a103*a104);
  a103=(a002-a103);
  a093=(a038*a103);
  a093=(a042*a093);
  a094=(a040/a023);
  a094=(a094*a104);
  a030=(a030/a028);
  a002=(a002/a027);
  a022=(a022/a027);
  a027=(2.*a023);
  a027=(a027*a104);
  a022=(a022*a027);
  a002=(a002+a022);
  a022=(2.*a028);
  a002=(a002/a022);
  a030=(a030*a002);
  a022=(a030/a023);
  a094=(a094-a022);
  a094=(a021*a094);
  a040=(a040*a050);
  a094=(a094+a040);
  a094=(a011*a094);
  a041=(a041*a016);
  a094=(a094-a041);
  a041=(a037/a028);
  a043=(a043/a028);
  a043=(a043*a002);
  a041=(a041-a043);
  a094=(a094-a041);
  a039=(a039*a094);
  a093=(a093+a039);
  a093=(a045*a093);
  a039=(a050/a023);
  a041=(a035/a023);
  a041=(a041*a104);
  a039=(a039+a041);
  a035=casadi_sq(a035);
  a035=(a026+a035);
  a039=(a039/a035);
  a035=(a044*a039);
  a093=(a093+a035);
  a035=(2.*a045);
  a035=(a035*a039);
  a035=(a048*a035);
  a041=(a024*a035);
  a043=(a047*a103);
  a041=(a041+a043);
  a041=(a033*a041);
  a043=(a031/a023);
  a043=(a043*a104);
  a040=(a030/a023);
  a043=(a043-a040);
  a043=(a021*a043);
  a031=(a031*a050);
  a043=(a043+a031);
  a043=(a014*a043);
  a032=(a032*a037);
  a043=(a043+a032);
  a032=(a016/a028);
  a029=(a029/a028);
  a029=(a029*a002);
  a032=(a032+a029);
  a043=(a043-a032);
  a049=(a049*a043);
  a041=(a041+a049);
  a093=(a093-a041);
  a041=(a001*a093);
  a041=(a091*a041);
  a049=(a020*a037);
  a032=(a049/a054);
  a029=(a055/a054);
  a031=(a020*a016);
  a029=(a029*a031);
  a032=(a032+a029);
  a055=casadi_sq(a055);
  a055=(a026+a055);
  a032=(a032/a055);
  a055=(a051*a032);
  a055=(a058*a055);
  a029=(2.*a053);
  a029=(a029*a049);
  a040=(2.*a054);
  a040=(a040*a031);
  a040=(a029-a040);
  a056=(a056*a040);
  a055=(a055+a056);
  a055=(a065*a055);
  a056=(a063/a054);
  a056=(a056*a031);
  a062=(a062/a061);
  a029=(a029/a060);
  a057=(a057/a060);
  a060=(2.*a054);
  a060=(a060*a031);
  a057=(a057*a060);
  a029=(a029+a057);
  a057=(2.*a061);
  a029=(a029/a057);
  a062=(a062*a029);
  a057=(a062/a054);
  a056=(a056-a057);
  a056=(a053*a056);
  a063=(a063*a049);
  a056=(a056+a063);
  a056=(a011*a056);
  a064=(a064*a016);
  a056=(a056-a064);
  a064=(a037/a061);
  a066=(a066/a061);
  a066=(a066*a029);
  a064=(a064-a066);
  a056=(a056-a064);
  a059=(a059*a056);
  a055=(a055+a059);
  a059=(2.*a052);
  a059=(a059*a032);
  a059=(a069*a059);
  a056=(a058*a059);
  a064=(a068*a040);
  a056=(a056+a064);
  a056=(a074*a056);
  a064=(a072/a054);
  a064=(a064*a031);
  a066=(a062/a054);
  a064=(a064-a066);
  a064=(a053*a064);
  a072=(a072*a049);
  a064=(a064+a072);
  a064=(a014*a064);
  a073=(a073*a037);
  a064=(a064+a073);
  a073=(a016/a061);
  a071=(a071/a061);
  a071=(a071*a029);
  a073=(a073+a071);
  a064=(a064-a073);
  a070=(a070*a064);
  a056=(a056+a070);
  a055=(a055-a056);
  a056=(a001*a055);
  a056=(a091*a056);
  a041=(a041+a056);
  a035=(a024*a035);
  a047=(a047*a103);
  a035=(a035+a047);
  a035=(a079*a035);
  a047=(a037/a028);
  a076=(a076/a028);
  a076=(a076*a002);
  a047=(a047-a076);
  a076=(a077/a023);
  a076=(a076*a104);
  a030=(a030/a023);
  a076=(a076-a030);
  a076=(a021*a076);
  a077=(a077*a050);
  a076=(a076+a077);
  a076=(a011*a076);
  a078=(a078*a016);
  a076=(a076-a078);
  a047=(a047-a076);
  a075=(a075*a047);
  a035=(a035+a075);
  a038=(a038*a103);
  a038=(a033*a038);
  a081=(a081*a043);
  a038=(a038+a081);
  a038=(a045*a038);
  a081=(a082*a039);
  a038=(a038+a081);
  a035=(a035-a038);
  a038=(a001*a035);
  a038=(a092*a038);
  a041=(a041-a038);
  a059=(a058*a059);
  a068=(a068*a040);
  a059=(a059+a068);
  a059=(a087*a059);
  a068=(a037/a061);
  a084=(a084/a061);
  a084=(a084*a029);
  a068=(a068-a084);
  a084=(a085/a054);
  a084=(a084*a031);
  a062=(a062/a054);
  a084=(a084-a062);
  a053=(a053*a084);
  a085=(a085*a049);
  a053=(a053+a085);
  a053=(a011*a053);
  a086=(a086*a016);
  a053=(a053-a086);
  a068=(a068-a053);
  a083=(a083*a068);
  a059=(a059+a083);
  a032=(a051*a032);
  a032=(a058*a032);
  a089=(a089*a040);
  a032=(a032+a089);
  a032=(a074*a032);
  a090=(a090*a064);
  a032=(a032+a090);
  a059=(a059-a032);
  a032=(a001*a059);
  a032=(a092*a032);
  a041=(a041-a032);
  a107=(a107*a103);
  a107=(a042*a107);
  a005=(a005*a094);
  a107=(a107+a005);
  a107=(a036*a107);
  a004=(a004*a039);
  a107=(a107+a004);
  a107=(a091*a107);
  a041=(a041+a107);
  a018=(a018*a103);
  a018=(a033*a018);
  a025=(a025*a043);
  a018=(a018+a025);
  a018=(a036*a018);
  a034=(a034*a039);
  a018=(a018+a034);
  a018=(a092*a018);
  a041=(a041+a018);
  a018=(a001*a092);
  a034=(a018*a037);
  a025=(a001*a091);
  a107=(a025*a016);
  a034=(a034-a107);
  a034=(a013*a034);
  a012=(a012*a034);
  a025=(a025*a011);
  a018=(a018*a014);
  a025=(a025+a018);
  a025=(a013*a025);
  a018=(a008*a016);
  a025=(a025*a018);
  a012=(a012-a025);
  a025=(a001*a091);
  a034=(a025*a037);
  a107=(a001*a016);
  a107=(a092*a107);
  a034=(a034+a107);
  a034=(a007*a034);
  a017=(a017*a034);
  a025=(a025*a014);
  a019=(a019*a092);
  a025=(a025-a019);
  a025=(a007*a025);
  a008=(a008*a037);
  a025=(a025*a008);
  a017=(a017+a025);
  a012=(a012+a017);
  a041=(a041-a012);
  if (res[0]!=0) res[0][1]=a041;
  a041=arg[2]? arg[2][15] : 0;
  a012=(a041*a037);
  a017=arg[2]? arg[2][8] : 0;
  a017=(a017*a016);
  a017=(a012-a017);
  a000=(a000*a017);
  a006=(a006*a009);
  a017=arg[2]? arg[2][6] : 0;
  a025=(a017*a016);
  a012=(a012-a025);
  a025=arg[2]? arg[2][7] : 0;
  a019=(a025*a037);
  a012=(a012+a019);
  a006=(a006*a012);
  a000=(a000-a006);
  a006=arg[2]? arg[2][13] : 0;
  a017=(a009*a017);
  a006=(a006-a017);
  a006=(a006*a008);
  a008=arg[2]? arg[2][11] : 0;
  a009=(a009*a025);
  a008=(a008+a009);
  a008=(a008*a018);
  a006=(a006-a008);
  a008=(a013*a023);
  a009=(a020*a037);
  a008=(a008*a009);
  a020=(a020*a014);
  a009=(a013*a104);
  a020=(a020*a009);
  a008=(a008-a020);
  a006=(a006+a008);
  a050=(a007*a050);
  a023=(a023*a050);
  a007=(a007*a021);
  a007=(a007*a104);
  a023=(a023-a007);
  a006=(a006-a023);
  a013=(a013*a041);
  a013=(a013*a018);
  a006=(a006-a013);
  a000=(a000-a006);
  a006=arg[2]? arg[2][16] : 0;
  a013=(a006*a011);
  a018=(a041*a014);
  a013=(a013-a018);
  a059=(a013*a059);
  a023=(a006*a016);
  a007=(a041*a037);
  a023=(a023+a007);
  a088=(a088*a023);
  a059=(a059-a088);
  a088=(a006*a037);
  a023=(a041*a016);
  a088=(a088-a023);
  a067=(a067*a088);
  a006=(a006*a014);
  a088=(a041*a011);
  a006=(a006+a088);
  a055=(a006*a055);
  a067=(a067+a055);
  a059=(a059+a067);
  a093=(a041*a093);
  a093=(a011*a093);
  a046=(a041*a046);
  a046=(a046*a016);
  a093=(a093-a046);
  a059=(a059+a093);
  a035=(a041*a035);
  a035=(a014*a035);
  a080=(a041*a080);
  a080=(a080*a037);
  a035=(a035+a080);
  a059=(a059-a035);
  a035=arg[2]? arg[2][30] : 0;
  a080=(a035*a014);
  a088=(a088-a080);
  a080=(a015*a103);
  a080=(a088*a080);
  a093=(a015*a024);
  a037=(a035*a037);
  a023=(a023+a037);
  a023=(a093*a023);
  a080=(a080-a023);
  a080=(a042*a080);
  a093=(a093*a088);
  a094=(a093*a094);
  a080=(a080+a094);
  a080=(a036*a080);
  a093=(a093*a042);
  a093=(a093*a039);
  a080=(a080+a093);
  a059=(a059+a080);
  a080=(a035*a011);
  a080=(a080+a018);
  a103=(a015*a103);
  a103=(a080*a103);
  a015=(a015*a024);
  a035=(a035*a016);
  a007=(a007-a035);
  a007=(a015*a007);
  a103=(a103+a007);
  a103=(a033*a103);
  a015=(a015*a080);
  a043=(a015*a043);
  a103=(a103+a043);
  a036=(a036*a103);
  a015=(a015*a033);
  a015=(a015*a039);
  a036=(a036+a015);
  a059=(a059+a036);
  a000=(a000+a059);
  if (res[0]!=0) res[0][2]=a000;
  a045=(2.*a045);
  a048=(a048*a045);
  a045=(a024*a048);
  a033=(a033*a045);
  a044=(a044-a033);
  a033=(a001*a044);
  a033=(a091*a033);
  a024=(a024*a048);
  a079=(a079*a024);
  a079=(a079-a082);
  a082=(a001*a079);
  a082=(a092*a082);
  a033=(a033-a082);
  if (res[1]!=0) res[1][0]=a033;
  a044=(a041*a044);
  a011=(a011*a044);
  a079=(a041*a079);
  a014=(a014*a079);
  a011=(a011-a014);
  if (res[1]!=0) res[1][1]=a011;
  a011=(a058*a051);
  a065=(a065*a011);
  a052=(2.*a052);
  a069=(a069*a052);
  a052=(a058*a069);
  a052=(a074*a052);
  a065=(a065-a052);
  a052=(a001*a065);
  a091=(a091*a052);
  a069=(a058*a069);
  a087=(a087*a069);
  a058=(a058*a051);
  a074=(a074*a058);
  a087=(a087-a074);
  a074=(a001*a087);
  a092=(a092*a074);
  a091=(a091-a092);
  if (res[1]!=0) res[1][2]=a091;
  a013=(a013*a087);
  a006=(a006*a065);
  a013=(a013+a006);
  if (res[1]!=0) res[1][3]=a013;
  a003=sin(a003);
  a001=(a001*a003);
  a001=(-a001);
  if (res[2]!=0) res[2][0]=a001;
  a010=sin(a010);
  a041=(a041*a010);
  a041=(-a041);
  if (res[2]!=0) res[2][1]=a041;
  if (res[2]!=0) res[2][2]=a026;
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
    case 2: return casadi_s5;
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


