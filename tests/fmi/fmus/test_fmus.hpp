// Where the tests find the FMUs: the project's own test FMUs (always built, tests/fmi/fmus) and
// the Reference FMUs (built from ../shared/reference-fmus when it exists). A test target gets the
// defines from superblock_use_test_fmus / superblock_use_reference_fmus (tests/fmi/fmus/CMakeLists.txt).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace sbtest::fmus {

#ifdef SUPERBLOCK_TEST_FMU_DIR
// fmi: 2 or 3; name: Lag, LagCrash, LagHang, LagOnce.
inline std::filesystem::path testFmu(int fmi, std::string_view name) {
  return std::filesystem::path(SUPERBLOCK_TEST_FMU_DIR) / ("fmi" + std::to_string(fmi)) /
         (std::string(name) + ".fmu");
}
// The unpacked form of testFmu (the folder the archive was packed from).
inline std::filesystem::path testFmuStage(int fmi, std::string_view name) {
  return std::filesystem::path(SUPERBLOCK_TEST_FMU_DIR) / "stage" / ("fmi" + std::to_string(fmi)) /
         std::string(name);
}
inline std::filesystem::path testFmuBinary(int fmi, std::string_view name) {
  return testFmuStage(fmi, name) / "binaries" / (fmi == 2 ? "linux64" : "x86_64-linux") /
         (std::string(name) + ".so");
}
#endif

#ifdef SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR
inline bool referenceFmusPresent() { return std::string_view(SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR) != ""; }
inline std::string referenceFmusMissing() {
  return "../shared/reference-fmus is absent (next to the source tree): the Reference FMU tests are skipped";
}
// model: BouncingBall, Dahlquist, Feedthrough, Stair, VanDerPol (FMI 3 also Clocks, Roberts).
inline std::filesystem::path referenceFmu(int fmi, std::string_view model) {
  return std::filesystem::path(fmi == 2 ? SUPERBLOCK_REFERENCE_FMUS_FMI2_DIR : SUPERBLOCK_REFERENCE_FMUS_FMI3_DIR) /
         (std::string(model) + ".fmu");
}
// The model's shipped reference output (<Model>_out.csv; Clocks has none).
inline std::filesystem::path referenceOutput(std::string_view model) {
  return std::filesystem::path(SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR) / std::string(model) /
         (std::string(model) + "_out.csv");
}
// Feedthrough's input (Feedthrough_in.csv).
inline std::filesystem::path referenceInput(std::string_view model) {
  return std::filesystem::path(SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR) / std::string(model) /
         (std::string(model) + "_in.csv");
}
#define SUPERBLOCK_SKIP_WITHOUT_REFERENCE_FMUS()                                 \
  do {                                                                           \
    if (!::sbtest::fmus::referenceFmusPresent()) GTEST_SKIP() << ::sbtest::fmus::referenceFmusMissing(); \
  } while (0)
#endif

}  // namespace sbtest::fmus
