#include "llm/CurlLibrary.h"

#include <dlfcn.h>

namespace humanav::llm {
namespace {

// The soname of Debian's libcurl4 (and libcurl4-openssl-dev's link target): ABI version 4.
constexpr const char* kSoname = "libcurl.so.4";

struct Loaded {
  CurlLibrary table{};
  std::string error;  // empty when every symbol was found
};

template <typename Function>
bool bind(void* handle, const char* name, Function*& slot, std::string& error) {
  slot = reinterpret_cast<Function*>(::dlsym(handle, name));
  if (!slot && error.empty()) error = std::string(kSoname) + " has no symbol " + name;
  return slot != nullptr;
}

Loaded load() {
  Loaded loaded;
  // RTLD_LOCAL: libcurl's own dependencies never become candidates for our symbols.
  void* handle = ::dlopen(kSoname, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* message = ::dlerror();
    loaded.error = message ? message : std::string("cannot load ") + kSoname;
    return loaded;
  }
  CurlLibrary& t = loaded.table;
  std::string& e = loaded.error;
  bind(handle, "curl_global_init", t.global_init, e);
  bind(handle, "curl_easy_init", t.easy_init, e);
  bind(handle, "curl_easy_setopt", t.easy_setopt, e);
  bind(handle, "curl_easy_perform", t.easy_perform, e);
  bind(handle, "curl_easy_getinfo", t.easy_getinfo, e);
  bind(handle, "curl_easy_cleanup", t.easy_cleanup, e);
  bind(handle, "curl_easy_strerror", t.easy_strerror, e);
  bind(handle, "curl_slist_append", t.slist_append, e);
  bind(handle, "curl_slist_free_all", t.slist_free_all, e);
  bind(handle, "curl_getdate", t.getdate, e);
  return loaded;
}

}  // namespace

const CurlLibrary* curlLibrary(std::string* why) {
  static const Loaded loaded = load();  // thread-safe initialisation, once
  if (!loaded.error.empty()) {
    if (why) *why = loaded.error;
    return nullptr;
  }
  return &loaded.table;
}

}  // namespace humanav::llm
