// prismesh-tetgen — TetGen's worker process, started by the fill (plugins/tetgen_fill/
// tetgen_job.h): the input on fd 0, the mesh or the failure on fd 3. It dies with the process
// that started it (named by its pid in argv[1]), so a killed run leaves no TetGen behind.
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include "plugins/tetgen_fill/tetgen_job.h"

int main(int argc, char** argv) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (argc != 2 || ::getppid() != std::atol(argv[1])) return 1;  // not started by a fill
  return prismesh::tetgen_worker(0, 3);
}
