// Issue 6, benchmark 6: the launch cost of Open MPI alone on this machine -- a program that only
// initialises and finalises MPI as `superblock sweep` does (MPI_THREAD_FUNNELED). bench_sweep runs
// it under the same mpirun settings as the sweep; its wall time on 1 and 2 ranks bounds the
// end-to-end parallel efficiency any program with the sweep's work could reach (bench/report.py).
#include <mpi.h>

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Finalize();
  return 0;
}
