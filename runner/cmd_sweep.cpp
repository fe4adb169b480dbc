// superblock sweep: run every case of a sweep file on a thread pool (and, under mpirun, on every
// rank), writing DIR/results.csv in case order, DIR/manifest.json and optional case folders.
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/output_files.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/host/sweep.hpp"
#include "sweep_mpi.hpp"
#include "sweep_progress.hpp"
#include "sweep_queues.hpp"

namespace superblock::cli {

namespace {

namespace fs = std::filesystem;

// Runs work(case) on `threads` threads, each taking the next case of the list until it is done.
void runPool(Worklist& list, unsigned threads, const std::function<void(std::size_t)>& work) {
  auto loop = [&] {
    for (std::size_t k = 0; list.next(k);) work(k);
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
}

unsigned threadOption(const QCommandLineParser& parser, bool mpi) {
  if (!parser.isSet("threads")) return mpi ? 1u : std::max(1u, std::thread::hardware_concurrency());
  bool ok = false;
  const int n = parser.value("threads").toInt(&ok);
  if (!ok || n < 1 || n > 4096)
    throw Error(ErrorCode::Usage, {}, "--threads expects a number of threads >= 1, got '" +
                                          parser.value("threads").toStdString() + "'");
  return static_cast<unsigned>(n);
}

}  // namespace

int sweepCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Run every case of SWEEP (format superblock-sweep/1, docs/sweeps.md), writing "
      "DIR/results.csv (one row per case, in case order), DIR/manifest.json and, when the sweep "
      "asks for signals, DIR/cases/<case>/. Under mpirun the cases are shared by the ranks.");
  parser.addPositionalArgument("SWEEP", "Sweep file (format superblock-sweep/1).");
  parser.addOption({"threads", "Worker threads per process (default: every core; 1 under mpirun).", "N"});
  parser.addOption({"out", "Output folder (default: out/<sweep file name>).", "DIR"});
  parser.addOption({"resume", "Keep the cases already in DIR/results.csv and run the rest."});
  parser.addOption({"format", "Per-case signal files: csv (default) or mat.", "csv|mat"});
  parser.addOption({"accelerate", "Run every case in accelerator mode (see run --accelerate); one compiled "
                                  "library for all the cases of one diagram structure."});
  parser.addOption({"quiet", "No progress display."});
  addPluginOptions(parser);
  addSolverOptions(parser);
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  std::unique_ptr<mpi::Session> session;
  const int result = guarded([&]() -> int {
    if (parser.positionalArguments().size() != 1)
      throw Error(ErrorCode::Usage, {}, "sweep expects exactly one SWEEP argument");
    const fs::path file = parser.positionalArguments().at(0).toStdString();
    const fs::path out = parser.isSet("out") ? fs::path(parser.value("out").toStdString())
                                             : fs::path("out") / file.stem();
    const SignalFormat format =
        parser.isSet("format") ? parseSignalFormat(parser.value("format").toStdString()) : SignalFormat::Csv;
    sweep::SweepSpec spec = sweep::loadSweep(file);
    spec.accelerate = parser.isSet("accelerate");
    LoadOptions solver;
    solverOptions(parser, solver);
    spec.solver = solver.solver;
    spec.step = solver.step, spec.rtol = solver.rtol, spec.atol = solver.atol;
    Registry registry;
    // On this thread: the plugins' Qt objects belong to it. Under mpirun rank 0 alone warns.
    const std::optional<mpi::Placement> placed = mpi::placementFromEnvironment();
    loadAllPlugins(registry, parser, !placed || placed->rank == 0);
    const unsigned threads = threadOption(parser, mpi::launched());
    const std::size_t total = sweep::caseCount(spec);
    const fs::path results = out / "results.csv";

    sweep::Layout layout;
    std::uint64_t first = 0;
    sweep::ResumePoint resume;
    std::unique_ptr<sweep::CaseDealer> dealer;
    std::unique_ptr<Worklist> list;
    std::unique_ptr<sweep::ResultsWriter> writer;
    std::unique_ptr<SweepProgress> progress;
    std::atomic<std::size_t> failures{0};
    Outbox box;  // ranks > 0: the local outcomes, sent by this thread
    auto run = [&](std::size_t k) { return sweep::runCase(spec, layout, registry, k, out, format); };
    auto record = [&](sweep::CaseOutcome o) {
      if (o.failed) ++failures;
      const bool failed = o.failed;
      writer->submit(std::move(o));
      progress->caseDone(failed);
    };

    // Everything before the first case: the probe, and on rank 0 the output folder, the resume
    // point and the manifest. `session` is null when run before MPI_Init (no resume: first = 0).
    auto prepare = [&](mpi::Placement at, const mpi::Session* session) {
      layout = sweep::Layout::probe(spec, registry);
      if (at.rank == 0) {
        output::makeOutputFolder(out);  // a folder others can write could hold forged results
        if (parser.isSet("resume")) {
          std::error_code ec;
          const fs::path manifest = out / "manifest.json";
          // Rows are kept only with the manifest that says which sweep wrote them.
          if (fs::exists(results, ec) && !fs::exists(manifest, ec))
            throw Error(ErrorCode::Usage, {manifest.string(), "", "", -1.0},
                        "cannot --resume " + results.string() + ": " + manifest.string() +
                            " is missing, so nothing shows which sweep wrote the rows (move the folder away, or "
                            "run without --resume)");
          if (fs::exists(manifest, ec)) {
            std::ifstream in(manifest);  // in the folder checked above: this user's own file
            const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
            if (!old.is_object() || old.value("/sweep/hash"_json_pointer, std::string()) != spec.hash ||
                old.value("/diagram/hash"_json_pointer, std::string()) != layout.diagram_hash)
              throw Error(ErrorCode::Usage, {manifest.string(), "/sweep/hash", "", -1.0},
                          "the sweep file or its diagram changed since " + out.string() +
                              " was written; expected the same sweep to --resume (or run it afresh without --resume)");
          }
          resume = sweep::resumeResults(results, layout, spec);
          first = resume.done;
        }
        std::vector<std::string> command_line;
        for (const QString& a : args) command_line.push_back(a.toStdString());
        output::writeFileReplacing(out / "manifest.json",
                                   sweep::manifest(spec, layout, registry, command_line, threads, at.size).dump(2) + "\n");
      }
      if (session) session->broadcast(first);
      dealer = std::make_unique<sweep::CaseDealer>(first, total, at.rank, at.size);
      // A rank > 0 asks for more while it still has a case per thread to run, so the answer
      // (rank 0 reads its messages every few ms) comes before its threads run dry.
      list = std::make_unique<Worklist>(*dealer, threads + 1, [&box] { box.wake(); });
      if (at.rank == 0) {
        writer = std::make_unique<sweep::ResultsWriter>(results, resume.header ? resume.kept : layout.headerLine(), first);
        progress = std::make_unique<SweepProgress>(total, first, resume.failures, parser.isSet("quiet"));
        failures = resume.failures;
      }
    };
    auto work = [&](bool root) {
      if (root) {
        runPool(*list, threads, [&](std::size_t k) { record(run(k)); });
      } else {
        runPool(*list, threads, [&](std::size_t k) { box.push(run(k)); });
        box.close();
      }
    };

    // MPI_Init waits some 55 ms on mpirun's daemon. Without --resume a rank knows its cases from
    // the launcher's environment, so it prepares and starts them meanwhile (issue 6: that wait is
    // a fixed cost the ranks cannot share).
    const std::optional<mpi::Placement> early = parser.isSet("resume") ? std::nullopt : mpi::placement();
    std::promise<void> prepared;
    std::jthread workers;
    if (early) {
      workers = std::jthread([&, at = *early] {
        try {
          prepare(at, nullptr);
        } catch (...) {
          prepared.set_exception(std::current_exception());
          return;
        }
        prepared.set_value();
        work(at.rank == 0);
      });
    }
    session = mpi::Session::start();
    const bool root = session->rank() == 0;
    if (early) {
      prepared.get_future().get();  // rethrows what prepare() threw
      if (early->rank != session->rank() || early->size != session->size())
        throw Error(ErrorCode::Internal, {}, "the launcher's environment placed this process at rank " +
                                                 std::to_string(early->rank) + " of " + std::to_string(early->size) +
                                                 ", MPI at rank " + std::to_string(session->rank()) + " of " +
                                                 std::to_string(session->size()));
    } else {
      prepare({session->rank(), session->size()}, session.get());
      workers = std::jthread([&] { work(root); });
    }

    if (!root) {
      // Sends what the threads finish; asks for cases when they run low, at most one question
      // out at a time, and looks for the answer every millisecond while one is.
      bool asked = false;
      for (sweep::CaseOutcome o;;) {
        if (!asked && list->low()) {
          session->ask();
          asked = true;
        }
        if (asked) {
          if (const std::optional<sweep::CaseRange> cases = session->answer()) {
            asked = false;
            if (cases->empty()) list->close();
            else list->add(*cases);
          }
        }
        const Outbox::Got got = box.pop(o, std::chrono::milliseconds(asked ? 1 : 100));
        if (got == Outbox::Got::Outcome) session->send(o);
        if (got == Outbox::Got::Closed) break;
      }
      session->done();
      return kExitOk;
    }
    session->receive(record, [&] { return dealer->forRank(); });
    workers.join();
    writer->check();
    progress->finish();
    if (writer->written() != total)
      throw Error(ErrorCode::Internal, {results.string(), "", "", -1.0},
                  "only " + std::to_string(writer->written()) + " of " + std::to_string(total) + " cases were written");
    // Every row is flushed: the sweep's own time ends here, before MPI_Finalize and mpirun's exit.
    const double elapsed = secondsSinceStart();
    if (!parser.isSet("quiet")) {
      char timing[96];
      std::snprintf(timing, sizeof timing, " in %.3f s (%.1f cases/s)", elapsed,
                    static_cast<double>(total - first) / elapsed);
      std::cout << (spec.name.empty() ? file.stem().string() : spec.name) << ": " << total << " cases ("
                << total - first << " run now), " << failures.load() << " failed" << timing << " -> "
                << results.string() << "\n";
    }
    return kExitOk;
  });
  if (session && session->active() && result != kExitOk) session->abort(result);
  return result;
}

}  // namespace superblock::cli
