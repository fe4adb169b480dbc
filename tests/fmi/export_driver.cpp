// A co-simulation master for the export tests, linked with nothing of Superblock (libc, libdl and
// the C++ runtime only) and run with an empty environment: it loads an FMU's binary by path and
// drives it through the FMI 3 or FMI 2 C API (our declarations, core/include/superblock/fmi).
//
//   export_driver PLAN
// PLAN, one item a line:
//   fmi 3|2 / binary PATH / resources PATH / token TOKEN / step H / steps N / stop T
//   param VR VALUE            (repeatable; set before initialization)
//   inputs VR:WIDTH ...       (FMI 2: WIDTH 1)
//   outputs VR:WIDTH ...
//   row V V ...               (N + 1 rows: the inputs at each communication point)
//   bad_step H                (instead of the loop: one doStep of H, print its status)
// Prints "out T V ..." per communication point (values as %a, exact), "status NAME CODE" on a
// failure, "loaded PATH" for each shared object in the process at the end, and log messages as
// "log ...".
#include <dlfcn.h>
#include <link.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "superblock/fmi/fmi2.h"
#include "superblock/fmi/fmi3.h"

namespace {

struct Ref {
  unsigned vr = 0;
  int width = 1;
};

struct Plan {
  int fmi = 3;
  std::string binary, resources, token;
  double step = 0.0, stop = 0.0, bad_step = 0.0;
  long steps = 0;
  std::vector<std::pair<unsigned, double>> params;
  std::vector<Ref> inputs, outputs;
  std::vector<std::vector<double>> rows;
};

std::vector<Ref> refs(std::istringstream& in) {
  std::vector<Ref> out;
  std::string item;
  while (in >> item) {
    Ref r;
    std::sscanf(item.c_str(), "%u:%d", &r.vr, &r.width);
    out.push_back(r);
  }
  return out;
}

void* sym(void* lib, const char* name) {
  void* p = dlsym(lib, name);
  if (!p) {
    std::printf("status missing_symbol %s\n", name);
    std::exit(3);
  }
  return p;
}

void log3(fmi3InstanceEnvironment, fmi3Status status, fmi3String category, fmi3String message) {
  std::printf("log %d %s %s\n", static_cast<int>(status), category ? category : "", message ? message : "");
}

void log2(fmi2ComponentEnvironment, fmi2String, fmi2Status status, fmi2String category, fmi2String message, ...) {
  // Our runtime passes "%s" and one string; enough for this driver.
  va_list args;
  va_start(args, message);
  char text[4096];
  std::vsnprintf(text, sizeof text, message, args);
  va_end(args);
  std::printf("log %d %s %s\n", static_cast<int>(status), category ? category : "", text);
}

int printLoaded(dl_phdr_info* info, size_t, void*) {
  if (info->dlpi_name && *info->dlpi_name) std::printf("loaded %s\n", info->dlpi_name);
  return 0;
}

void printOutputs(double t, const std::vector<double>& y) {
  std::printf("out %a", t);
  for (double v : y) std::printf(" %a", v);
  std::printf("\n");
}

std::size_t total(const std::vector<Ref>& r) {
  std::size_t n = 0;
  for (const Ref& x : r) n += static_cast<std::size_t>(x.width);
  return n;
}

std::vector<unsigned> vrs(const std::vector<Ref>& r) {
  std::vector<unsigned> v;
  for (const Ref& x : r) v.push_back(x.vr);
  return v;
}

int run3(const Plan& p, void* lib) {
  auto instantiate = reinterpret_cast<fmi3InstantiateCoSimulationTYPE*>(sym(lib, "fmi3InstantiateCoSimulation"));
  auto enter = reinterpret_cast<fmi3EnterInitializationModeTYPE*>(sym(lib, "fmi3EnterInitializationMode"));
  auto exit_ = reinterpret_cast<fmi3ExitInitializationModeTYPE*>(sym(lib, "fmi3ExitInitializationMode"));
  auto set = reinterpret_cast<fmi3SetFloat64TYPE*>(sym(lib, "fmi3SetFloat64"));
  auto get = reinterpret_cast<fmi3GetFloat64TYPE*>(sym(lib, "fmi3GetFloat64"));
  auto step = reinterpret_cast<fmi3DoStepTYPE*>(sym(lib, "fmi3DoStep"));
  auto terminate = reinterpret_cast<fmi3TerminateTYPE*>(sym(lib, "fmi3Terminate"));
  auto free_ = reinterpret_cast<fmi3FreeInstanceTYPE*>(sym(lib, "fmi3FreeInstance"));
  fmi3Instance c = instantiate("export_driver", p.token.c_str(), p.resources.c_str(), false, false, false, false,
                               nullptr, 0, nullptr, log3, nullptr);
  if (!c) {
    std::printf("status instantiate null\n");
    return 1;
  }
  for (const auto& [vr, v] : p.params)
    if (set(c, &vr, 1, &v, 1) != fmi3OK) return std::printf("status set_param error\n"), 1;
  if (enter(c, false, 0.0, 0.0, p.stop > 0.0, p.stop) != fmi3OK) return std::printf("status enter error\n"), 1;
  const std::vector<unsigned> in = vrs(p.inputs), out = vrs(p.outputs);
  std::vector<double> y(total(p.outputs));
  if (!p.rows.empty() && set(c, in.data(), in.size(), p.rows[0].data(), p.rows[0].size()) != fmi3OK)
    return std::printf("status set_input error\n"), 1;
  if (exit_(c) != fmi3OK) return std::printf("status exit error\n"), 1;
  if (p.bad_step > 0.0) {
    fmi3Boolean ev = false, term = false, early = false;
    double last = 0.0;
    const fmi3Status s = step(c, 0.0, p.bad_step, true, &ev, &term, &early, &last);
    std::printf("status bad_step %d\n", static_cast<int>(s));
    free_(c);
    return 0;
  }
  for (long k = 0; k <= p.steps; ++k) {
    const double t = static_cast<double>(k) * p.step;
    if (set(c, in.data(), in.size(), p.rows[static_cast<std::size_t>(k)].data(), p.rows[static_cast<std::size_t>(k)].size()) != fmi3OK)
      return std::printf("status set_input error\n"), 1;
    if (get(c, out.data(), out.size(), y.data(), y.size()) != fmi3OK) return std::printf("status get error\n"), 1;
    printOutputs(t, y);
    if (k == p.steps) break;
    fmi3Boolean ev = false, term = false, early = false;
    double last = 0.0;
    if (step(c, t, p.step, true, &ev, &term, &early, &last) != fmi3OK) return std::printf("status do_step error\n"), 1;
  }
  if (terminate(c) != fmi3OK) return std::printf("status terminate error\n"), 1;
  free_(c);
  return 0;
}

int run2(const Plan& p, void* lib) {
  auto instantiate = reinterpret_cast<fmi2InstantiateTYPE*>(sym(lib, "fmi2Instantiate"));
  auto setup = reinterpret_cast<fmi2SetupExperimentTYPE*>(sym(lib, "fmi2SetupExperiment"));
  auto enter = reinterpret_cast<fmi2EnterInitializationModeTYPE*>(sym(lib, "fmi2EnterInitializationMode"));
  auto exit_ = reinterpret_cast<fmi2ExitInitializationModeTYPE*>(sym(lib, "fmi2ExitInitializationMode"));
  auto set = reinterpret_cast<fmi2SetRealTYPE*>(sym(lib, "fmi2SetReal"));
  auto get = reinterpret_cast<fmi2GetRealTYPE*>(sym(lib, "fmi2GetReal"));
  auto step = reinterpret_cast<fmi2DoStepTYPE*>(sym(lib, "fmi2DoStep"));
  auto terminate = reinterpret_cast<fmi2TerminateTYPE*>(sym(lib, "fmi2Terminate"));
  auto free_ = reinterpret_cast<fmi2FreeInstanceTYPE*>(sym(lib, "fmi2FreeInstance"));
  const fmi2CallbackFunctions cb{log2, std::calloc, std::free, nullptr, nullptr};
  const std::string uri = "file://" + p.resources;
  fmi2Component c = instantiate("export_driver", fmi2CoSimulation, p.token.c_str(), uri.c_str(), &cb, fmi2False, fmi2False);
  if (!c) return std::printf("status instantiate null\n"), 1;
  if (setup(c, fmi2False, 0.0, 0.0, p.stop > 0.0, p.stop) != fmi2OK) return std::printf("status setup error\n"), 1;
  for (const auto& [vr, v] : p.params)
    if (set(c, &vr, 1, &v) != fmi2OK) return std::printf("status set_param error\n"), 1;
  if (enter(c) != fmi2OK) return std::printf("status enter error\n"), 1;
  const std::vector<unsigned> in = vrs(p.inputs), out = vrs(p.outputs);
  std::vector<double> y(total(p.outputs));
  if (!p.rows.empty() && set(c, in.data(), in.size(), p.rows[0].data()) != fmi2OK) return std::printf("status set_input error\n"), 1;
  if (exit_(c) != fmi2OK) return std::printf("status exit error\n"), 1;
  if (p.bad_step > 0.0) {
    std::printf("status bad_step %d\n", static_cast<int>(step(c, 0.0, p.bad_step, fmi2True)));
    free_(c);
    return 0;
  }
  for (long k = 0; k <= p.steps; ++k) {
    const double t = static_cast<double>(k) * p.step;
    if (set(c, in.data(), in.size(), p.rows[static_cast<std::size_t>(k)].data()) != fmi2OK)
      return std::printf("status set_input error\n"), 1;
    if (get(c, out.data(), out.size(), y.data()) != fmi2OK) return std::printf("status get error\n"), 1;
    printOutputs(t, y);
    if (k == p.steps) break;
    if (step(c, t, p.step, fmi2True) != fmi2OK) return std::printf("status do_step error\n"), 1;
  }
  if (terminate(c) != fmi2OK) return std::printf("status terminate error\n"), 1;
  free_(c);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: export_driver PLAN\n"), 2;
  Plan p;
  std::ifstream file(argv[1]);
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "fmi") in >> p.fmi;
    else if (key == "binary") in >> p.binary;
    else if (key == "resources") in >> p.resources;
    else if (key == "token") in >> p.token;
    else if (key == "step") in >> p.step;
    else if (key == "steps") in >> p.steps;
    else if (key == "stop") in >> p.stop;
    else if (key == "bad_step") in >> p.bad_step;
    else if (key == "param") {
      unsigned vr = 0;
      double v = 0.0;
      in >> vr >> v;
      p.params.emplace_back(vr, v);
    } else if (key == "inputs") p.inputs = refs(in);
    else if (key == "outputs") p.outputs = refs(in);
    else if (key == "row") {
      std::vector<double> row;
      std::string v;
      while (in >> v) row.push_back(std::strtod(v.c_str(), nullptr));
      p.rows.push_back(row);
    }
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  void* lib = dlopen(p.binary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) return std::printf("status dlopen %s\n", dlerror()), 1;
  const int rc = p.fmi == 3 ? run3(p, lib) : run2(p, lib);
  dl_iterate_phdr(printLoaded, nullptr);
  return rc;
}
