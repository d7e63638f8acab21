// libcurl, loaded on the first request instead of linked (issue 8 / issue 10).
//
// Linking libcurl4-openssl made every run of humanav load about 30 more shared objects (OpenSSL, nghttp2,
// LDAP, Kerberos, ...) and relocate them: callgrind put the dynamic loader at 28% of a `verify`
// that never touches the network. Only llm/Http.cc talks to libcurl, and only when a model is
// asked, so it reaches libcurl through this table, filled by dlopen("libcurl.so.4") the first time
// it is needed. The header <curl/curl.h> is still used for the types and constants (the ABI of
// libcurl.so.4 is stable).
#pragma once

#include <curl/curl.h>

#include <ctime>
#include <string>

namespace humanav::llm {

struct CurlLibrary {
  CURLcode (*global_init)(long flags);
  CURL* (*easy_init)();
  CURLcode (*easy_setopt)(CURL* handle, CURLoption option, ...);
  CURLcode (*easy_perform)(CURL* handle);
  CURLcode (*easy_getinfo)(CURL* handle, CURLINFO info, ...);
  void (*easy_cleanup)(CURL* handle);
  const char* (*easy_strerror)(CURLcode code);
  curl_slist* (*slist_append)(curl_slist* list, const char* text);
  void (*slist_free_all)(curl_slist* list);
  time_t (*getdate)(const char* date, const time_t* unused);
};

// The loaded library, or nullptr when it cannot be loaded (then *why, if given, says why: the
// loader's message). Loaded once per process; thread-safe. It is never unloaded.
const CurlLibrary* curlLibrary(std::string* why = nullptr);

}  // namespace humanav::llm
