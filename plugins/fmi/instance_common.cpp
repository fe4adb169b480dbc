#include "instance_common.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace superblock::fmi {

bool carriedAsDouble(Type t) {
  switch (t) {
    case Type::String:
    case Type::Binary:
    case Type::Clock: return false;
    default: return true;
  }
}

void ValueSet::add(const Variable& v, std::size_t first, std::size_t elements) {
  Group* g = nullptr;
  for (Group& x : groups_)
    if (x.type == v.type) g = &x;
  if (!g) {
    groups_.emplace_back();
    g = &groups_.back();
    g->type = v.type;
  }
  g->vrs.push_back(v.vr);
  g->first.push_back(first);
  g->count.push_back(elements);
  g->elements += elements;
  g->raw.assign(g->elements * 8, 0);
  size_ = std::max(size_, first + elements);
}

namespace detail {

Library::Library(const std::string& path, const std::string& fmu_name) : path_(path), fmu_(fmu_name) {
  dlerror();
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw Error(ErrorCode::Fmu, {}, fmu_ + ": cannot load its binary " + path + ": " + (why ? why : "dlopen failed"));
  }
}

Library::~Library() {
  if (handle_) dlclose(handle_);
}

void* Library::optionalSymbol(const char* name) const { return dlsym(handle_, name); }

void* Library::symbol(const char* name) const {
  void* p = dlsym(handle_, name);
  if (!p)
    throw Error(ErrorCode::Fmu, {}, fmu_ + ": its binary " + path_ + " does not export " + name +
                                        ", which the standard requires of this interface");
  return p;
}

std::string fileUri(const std::filesystem::path& dir) {
  const std::string p = std::filesystem::absolute(dir).lexically_normal().string();
  std::string out = "file://";
  static const char* hex = "0123456789ABCDEF";
  for (unsigned char c : p) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (out.back() != '/') out += '/';
  return out;
}

const char* statusWord(int status) {
  switch (status) {
    case 0: return "ok";
    case 1: return "warning";
    case 2: return "discard";
    case 3: return "error";
    case 4: return "fatal";
    case 5: return "pending";
    default: return "unknown status";
  }
}

void callFailed(const std::string& function, int status, bool running) {
  throw Error(running ? ErrorCode::BlockFailure : ErrorCode::Fmu, {},
              "the FMU's " + function + " returned " + statusWord(status) + " (its messages, if any, are above and in run.json)");
}

}  // namespace detail
}  // namespace superblock::fmi

namespace superblock::fmi {

std::unique_ptr<Instance> openFmi2Instance(const UnpackedFmu&, const std::string&, Kind, const InstanceOptions&, LogSink&);
std::unique_ptr<Instance> openFmi3Instance(const UnpackedFmu&, const std::string&, Kind, const InstanceOptions&, LogSink&);

std::unique_ptr<Instance> openInstance(const UnpackedFmu& fmu, const std::string& fmu_name, Kind kind,
                                       const InstanceOptions& options, LogSink& sink) {
  return fmu.description.version == Version::Fmi2 ? openFmi2Instance(fmu, fmu_name, kind, options, sink)
                                                  : openFmi3Instance(fmu, fmu_name, kind, options, sink);
}

}  // namespace superblock::fmi
