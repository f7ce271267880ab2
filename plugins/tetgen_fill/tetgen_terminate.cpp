// prismesh — replaces TetGen 1.5's terminatetetgen (a weak symbol in libtet.so). The stock one
// frees the mesh and then throws, so unwinding frees it again and a caught error segfaults
// (DEPENDENCIES.md). This one only throws; ~tetgenmesh frees once while unwinding.
// tetgen.h is deliberately not included: it defines the inline original.
class tetgenmesh;

void terminatetetgen(tetgenmesh*, int code) { throw code; }
