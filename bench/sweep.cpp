// Issue 6, benchmark 6: cases per second of a 200-case noise Monte Carlo of the flagship
// (bench/sweep/monte_carlo_200.json), run end to end by the CLI as a user runs it -- on 1 and 2
// threads (superblock sweep --threads N), and on 1 and 2 MPI ranks of one thread each (mpirun -n N).
// Wall time (UseRealTime): the parallel efficiency is rate(2) / (2 rate(1)), computed by
// bench/report.py. The counter cases_per_s is that rate.
#include <benchmark/benchmark.h>

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace {

constexpr int kCases = 200;

void sweep(benchmark::State& state, bool mpi) {
  const int n = static_cast<int>(state.range(0));
  const QString out = QString("%1/bench_sweep_%2_%3").arg(SUPERBLOCK_BENCH_OUT, mpi ? "ranks" : "threads").arg(n);
  QStringList sweep_args = {"sweep", SUPERBLOCK_SOURCE_DIR "/bench/sweep/monte_carlo_200.json", "--quiet",
                            "--out", out};
  QString program = SUPERBLOCK_CLI;
  QStringList args;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (mpi) {
    if (QString(SUPERBLOCK_MPIRUN).isEmpty()) {
      state.SkipWithError("mpirun not installed");
      return;
    }
    // As in tests/sweep: root in containers, shared memory between the ranks of one machine; and
    // the ob1 messaging layer, whose start costs 60 ms instead of the 260 ms of probing for
    // cluster fabrics (OpenMPI's default) -- docs/sweeps.md.
    env.insert("OMPI_MCA_pml", "ob1");
    env.insert("OMPI_ALLOW_RUN_AS_ROOT", "1");
    env.insert("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    env.insert("OMPI_MCA_btl", "self,vader");
    env.insert("OMPI_MCA_btl_vader_single_copy_mechanism", "none");
    program = SUPERBLOCK_MPIRUN;
    args = QStringList{"--oversubscribe", "-n", QString::number(n), SUPERBLOCK_CLI} + sweep_args +
           QStringList{"--threads", "1"};
  } else {
    args = sweep_args + QStringList{"--threads", QString::number(n)};
  }
  for (auto _ : state) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForFinished(-1) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
      state.SkipWithError(("the sweep failed: " + p.readAll().toStdString()).c_str());
      return;
    }
  }
  state.counters["cases_per_s"] =
      benchmark::Counter(static_cast<double>(kCases) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_Sweep_Threads(benchmark::State& state) { sweep(state, false); }
void BM_Sweep_MpiRanks(benchmark::State& state) { sweep(state, true); }

BENCHMARK(BM_Sweep_Threads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Sweep_MpiRanks)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
