// The compiler driver of accelerated plans (compiler.hpp), through QProcess.
#include "accelerate/compiler.hpp"

#include <cstdlib>

#include <QProcess>
#include <QStringList>

#include "superblock/sdk/error.hpp"

#ifndef SUPERBLOCK_CXX_COMPILER
#define SUPERBLOCK_CXX_COMPILER "c++"
#endif

namespace superblock {

namespace fs = std::filesystem;

namespace {

// The flags of the generated code. No -ffast-math and no contraction into FMA: the inlined
// statements must round as the blocks' own compiled methods do.
const QStringList kFlags = {"-std=c++17", "-O2", "-fPIC", "-shared", "-ffp-contract=off", "-fno-math-errno"};

}  // namespace

std::string planCompiler() {
  if (const char* c = std::getenv("SUPERBLOCK_CXX"); c && *c) return c;
  return SUPERBLOCK_CXX_COMPILER;
}

std::string planFlags() { return kFlags.join(' ').toStdString(); }

void compilePlan(const std::string& cxx, const fs::path& source, const fs::path& library) {
  std::error_code ec;
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(QString::fromStdString(cxx), QStringList(kFlags) << "-o" << QString::fromStdString(library.string())
                                                         << QString::fromStdString(source.string()));
  if (!p.waitForStarted(30000))
    throw Error(ErrorCode::Accelerator, {}, "cannot run the C++ compiler '" + cxx +
                                                "' for the accelerated plan (set SUPERBLOCK_CXX to one)");
  if (!p.waitForFinished(300000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    const std::string log = p.readAll().left(2000).toStdString();
    throw Error(ErrorCode::Accelerator, {}, "the C++ compiler '" + cxx + "' failed on the accelerated plan (" +
                                                std::to_string(fs::file_size(source, ec)) +
                                                " bytes of source, removed; the run goes on interpreted if it "
                                                "can):\n" + log);
  }
}

}  // namespace superblock
