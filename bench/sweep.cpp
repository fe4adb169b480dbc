// Issue 6, benchmark 6: cases per second of a 200-case noise Monte Carlo of the flagship
// (bench/sweep/monte_carlo_200.json), run end to end by the CLI as a user runs it -- on 1 and 2
// threads (superblock sweep --threads N), and on 1 and 2 MPI ranks of one thread each (mpirun -n N).
// Wall time (UseRealTime): the parallel efficiency is rate(2) / (2 rate(1)), computed by
// bench/report.py. Counters:
//   cases_per_s        end to end: the process (or mpirun) from start to exit;
//   sweep_cases_per_s  on the sweep's own clock, as its summary line reports it: from the start of
//                      the (rank 0) process to the last row of results.csv written, so without
//                      mpirun's launch before the ranks and MPI_Finalize after the last row.
// BM_MpiLaunch_Bare runs a program that only initialises and finalises MPI, under the same mpirun
// settings: the launcher's share of the end-to-end time.
#include <benchmark/benchmark.h>

#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

namespace {

constexpr int kCases = 200;

// As in tests/sweep: root in containers, shared memory between the ranks of one machine; and the
// ob1 messaging layer, whose start costs 60 ms instead of the 260 ms of probing for cluster
// fabrics (OpenMPI's default) -- docs/sweeps.md.
QProcessEnvironment mpiEnvironment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("OMPI_MCA_pml", "ob1");
  env.insert("OMPI_ALLOW_RUN_AS_ROOT", "1");
  env.insert("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
  env.insert("OMPI_MCA_btl", "self,vader");
  env.insert("OMPI_MCA_btl_vader_single_copy_mechanism", "none");
  return env;
}

QStringList mpirunArgs(int ranks, const QString& program, const QStringList& args) {
  return QStringList{"--oversubscribe", "-n", QString::number(ranks), program} + args;
}

// Runs the program to its end; false (and the benchmark skipped with its output) when it failed.
bool runToEnd(benchmark::State& state, const QString& program, const QStringList& args,
              const QProcessEnvironment& env, QString& output) {
  QProcess p;
  p.setProcessEnvironment(env);
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(program, args);
  const bool ok = p.waitForFinished(-1) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  output = QString::fromUtf8(p.readAll());
  if (!ok) state.SkipWithError(("the run failed: " + output.toStdString()).c_str());
  return ok;
}

bool mpiMissing(benchmark::State& state) {
  if (!QString(SUPERBLOCK_MPIRUN).isEmpty()) return false;
  state.SkipWithError("mpirun not installed");
  return true;
}

void sweep(benchmark::State& state, bool mpi) {
  const int n = static_cast<int>(state.range(0));
  if (mpi && mpiMissing(state)) return;
  const QString out = QString("%1/bench_sweep_%2_%3").arg(SUPERBLOCK_BENCH_OUT, mpi ? "ranks" : "threads").arg(n);
  const QStringList sweep_args = {"sweep", SUPERBLOCK_SOURCE_DIR "/bench/sweep/monte_carlo_200.json", "--out", out,
                                  "--threads", mpi ? "1" : QString::number(n)};
  const QString program = mpi ? QString(SUPERBLOCK_MPIRUN) : QString(SUPERBLOCK_CLI);
  const QStringList args = mpi ? mpirunArgs(n, SUPERBLOCK_CLI, sweep_args) : sweep_args;
  const QProcessEnvironment env = mpi ? mpiEnvironment() : QProcessEnvironment::systemEnvironment();
  // The summary line: "NAME: 200 cases (200 run now), 0 failed in 0.903 s (221.4 cases/s) -> ..."
  static const QRegularExpression summary(R"( failed in ([0-9.]+) s \()");
  double own_seconds = 0.0;
  for (auto _ : state) {
    QString output;
    if (!runToEnd(state, program, args, env, output)) return;
    const QRegularExpressionMatch m = summary.match(output);
    if (!m.hasMatch()) {
      state.SkipWithError(("no summary line in the sweep's output: " + output.toStdString()).c_str());
      return;
    }
    own_seconds += m.captured(1).toDouble();
  }
  const double cases = static_cast<double>(kCases) * static_cast<double>(state.iterations());
  state.counters["cases_per_s"] = benchmark::Counter(cases, benchmark::Counter::kIsRate);
  state.counters["sweep_cases_per_s"] = cases / own_seconds;
}

void BM_Sweep_Threads(benchmark::State& state) { sweep(state, false); }
void BM_Sweep_MpiRanks(benchmark::State& state) { sweep(state, true); }

void BM_MpiLaunch_Bare(benchmark::State& state) {
  if (mpiMissing(state)) return;
  if (QString(SUPERBLOCK_MPI_BARE).isEmpty()) {
    state.SkipWithError("built without MPI's headers (libopenmpi-dev)");
    return;
  }
  const QProcessEnvironment env = mpiEnvironment();
  const QStringList args = mpirunArgs(static_cast<int>(state.range(0)), SUPERBLOCK_MPI_BARE, {});
  for (auto _ : state) {
    QString output;
    if (!runToEnd(state, SUPERBLOCK_MPIRUN, args, env, output)) return;
  }
}

BENCHMARK(BM_Sweep_Threads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Sweep_MpiRanks)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_MpiLaunch_Bare)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
