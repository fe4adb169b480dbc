// Wiring checks: unknown blocks and ports, reversed connections, inputs fed twice or not at all,
// block creation failures; each error located by file, pointer and block path.
#include <gtest/gtest.h>

#include "test_blocks.hpp"

using namespace sbtest;

namespace {

DiagramBuilder chain() {
  DiagramBuilder b;
  b.block("cmd", "Constant", {{"value", {1.0}}})
      .block("gain", "Gain", {{"K", {2.0}}})
      .block("plant", "Probe");
  return b;
}

TEST(Wiring, UnknownBlockSuggestsId) {
  DiagramBuilder b = chain();
  b.connect("cmd.y", "gain.u").connect("gian.y", "plant.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::UnknownPort);
  EXPECT_EQ(e.where().file, "test.json");
  EXPECT_EQ(e.where().pointer, "/connections/1");
  EXPECT_NE(e.message().find("no block 'gian'"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("did you mean 'gain'?"), std::string::npos) << e.what();
}

TEST(Wiring, UnknownPortSuggestsPort) {
  DiagramBuilder b = chain();
  b.connect("cmd.y", "gain.uu").connect("gain.y", "plant.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::UnknownPort);
  EXPECT_EQ(e.where().pointer, "/connections/0");
  EXPECT_EQ(e.where().block_path, "gain");
  EXPECT_NE(e.message().find("has no input 'uu'; did you mean 'u'?"), std::string::npos) << e.what();
}

TEST(Wiring, ReversedConnectionSaysWhichEnd) {
  {
    DiagramBuilder b = chain();
    b.connect("gain.u", "cmd.y");
    Error e = compileError(b);
    EXPECT_EQ(e.code(), ErrorCode::Connection);
    EXPECT_NE(e.message().find("connection from 'gain.u': 'u' is an input of 'gain'"),
              std::string::npos)
        << e.what();
  }
  {
    DiagramBuilder b = chain();
    b.connect("cmd.y", "gain.y");
    Error e = compileError(b);
    EXPECT_EQ(e.code(), ErrorCode::Connection);
    EXPECT_NE(e.message().find("connection to 'gain.y': 'y' is an output of 'gain'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Wiring, InputFedTwice) {
  DiagramBuilder b = chain();
  b.connect("gain.y", "plant.u").connect("cmd.y", "gain.u").connect("cmd.y", "plant.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Connection);
  EXPECT_EQ(e.message(), "input 'plant.u' is fed twice: by /connections/0 and /connections/2");
  EXPECT_EQ(e.where().pointer, "/connections/2");
  EXPECT_EQ(e.where().block_path, "plant");
}

TEST(Wiring, InputNotConnected) {
  DiagramBuilder b = chain();
  b.connect("cmd.y", "gain.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Connection);
  EXPECT_EQ(e.message(), "input 'plant.u' is not connected");
  EXPECT_EQ(e.where().file, "test.json");
  EXPECT_EQ(e.where().pointer, "/blocks/2");
  EXPECT_EQ(e.where().block_path, "plant");
}

TEST(Wiring, ErrorsInsideSuperblockUseItsPointersAndPaths) {
  DiagramBuilder inner;
  inner.block("e", "Inport").block("g", "Gain").block("s", "Probe").connect("e.y", "s.u");
  DiagramBuilder b;
  b.block("cmd", "Constant", {{"value", {1.0}}}).superblock("ctrl", inner).connect("cmd.y", "ctrl.e");
  Error e = compileError(b);
  EXPECT_EQ(e.message(), "input 'g.u' is not connected");
  EXPECT_EQ(e.where().pointer, "/blocks/1/diagram/blocks/1");
  EXPECT_EQ(e.where().block_path, "ctrl/g");
}

TEST(Wiring, UnconnectedSuperblockInputNamesThePort) {
  DiagramBuilder inner;
  inner.block("e", "Inport").block("s", "Probe").connect("e.y", "s.u");
  DiagramBuilder b;
  b.superblock("ctrl", inner);
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Connection);
  EXPECT_EQ(e.message(), "input 'ctrl.e' is not connected");
  EXPECT_EQ(e.where().pointer, "/blocks/0");
}

TEST(Wiring, UnconnectedOutputIsFine) {
  DiagramBuilder b = chain();
  b.connect("cmd.y", "gain.u").connect("cmd.y", "plant.u");  // gain.y feeds nothing
  DiagramNode d = b.build();
  std::unique_ptr<Model> m = compile(d, testRegistry());
  EXPECT_EQ(m->blocks().size(), 3u);
  EXPECT_EQ(m->findSignal("plant.u"), m->findSignal("cmd.y"));
}

TEST(Wiring, CreateFailureGetsBlockLocation) {
  DiagramBuilder b;
  b.block("a", "Constant", {{"value", {1.0}}}).block("bad", "FailsWithError");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::ParamValue);  // the block's code is kept
  EXPECT_EQ(e.where().pointer, "/blocks/1");
  EXPECT_EQ(e.where().block_path, "bad");
  EXPECT_EQ(e.message(), "value out of range");
}

TEST(Wiring, CreateExceptionIsPluginError) {
  DiagramBuilder b;
  b.block("bad", "FailsWithException");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Plugin);
  EXPECT_EQ(e.where().block_path, "bad");
  EXPECT_EQ(e.message(), "block type 'FailsWithException' (plugin 'builtin') failed to create: boom");
}

TEST(Wiring, UnknownBlockType) {
  DiagramBuilder b;
  b.block("g", "Gian");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::UnknownBlockType);
  EXPECT_EQ(e.where().pointer, "/blocks/0");
  EXPECT_NE(e.message().find("did you mean 'Gain'?"), std::string::npos) << e.what();
}

}  // namespace
