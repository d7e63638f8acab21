// Google Benchmark for the string interner: the production table of ir/Symbol.cc (arena records
// found through a hand-written open-addressing table) against the same records found through an
// absl::flat_hash_set with heterogeneous lookup, the alternative issue 8 asked us to measure.
// Both intern fresh strings (the constants of a big fact file) and look up known ones (the
// predicate name of every fact). docs/PERFORMANCE.md ("Issue 8") has the figures and the choice.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "absl/hash/hash.h"
#include "ir/Symbol.h"

namespace {

// The absl variant: the same arena records, found by an absl::flat_hash_set keyed on their text.
class AbslTable {
 public:
  const char* intern(std::string_view text) {
    std::lock_guard<std::mutex> lock(mutex_);  // as the production table: Symbols are shared by threads
    auto found = records_.find(text);
    if (found != records_.end()) return *found;
    const char* record = store(text);
    records_.insert(record);
    return record;
  }

 private:
  static std::string_view view(const char* record) {
    std::uint32_t length;
    std::memcpy(&length, record, sizeof length);
    return {record + sizeof length, length};
  }
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view t) const { return absl::Hash<std::string_view>()(t); }
    std::size_t operator()(const char* r) const { return (*this)(view(r)); }
  };
  struct Eq {
    using is_transparent = void;
    static std::string_view text(std::string_view t) { return t; }
    static std::string_view text(const char* r) { return view(r); }
    template <class A, class B>
    bool operator()(const A& a, const B& b) const {
      return text(a) == text(b);
    }
  };
  const char* store(std::string_view text) {
    std::size_t need = sizeof(std::uint32_t) + text.size();
    if (blocks_.empty() || used_ + need > kBlockSize) {
      blocks_.push_back(std::make_unique<char[]>(kBlockSize));
      used_ = 0;
    }
    char* record = blocks_.back().get() + used_;
    auto length = static_cast<std::uint32_t>(text.size());
    std::memcpy(record, &length, sizeof length);
    std::memcpy(record + sizeof length, text.data(), text.size());
    used_ += need;
    return record;
  }
  static constexpr std::size_t kBlockSize = 1 << 20;
  std::mutex mutex_;
  std::vector<std::unique_ptr<char[]>> blocks_;
  std::size_t used_ = 0;
  absl::flat_hash_set<const char*, Hash, Eq> records_;
};

std::vector<std::string> names(std::int64_t count, const std::string& prefix) {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::int64_t k = 0; k < count; ++k) out.push_back(prefix + std::to_string(k));
  return out;
}

struct Production {
  const char* intern(std::string_view t) { return humanav::Symbol::intern(t).str().data(); }
};

// Fresh strings: every iteration uses a prefix of its own, so every intern() inserts.
template <class Table>
void BM_InternFresh(benchmark::State& state) {
  static Table table;
  static int round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::string> batch = names(state.range(0), "fresh" + std::to_string(round++) + "_");
    state.ResumeTiming();
    for (const auto& name : batch) benchmark::DoNotOptimize(table.intern(name));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
// Strings interned already: lookups only.
template <class Table>
void BM_InternExisting(benchmark::State& state) {
  static Table table;
  std::vector<std::string> batch = names(state.range(0), "known_");
  for (const auto& name : batch) table.intern(name);
  for (auto _ : state)
    for (const auto& name : batch) benchmark::DoNotOptimize(table.intern(name));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_TEMPLATE(BM_InternFresh, Production)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_InternFresh, AbslTable)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_InternExisting, Production)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_InternExisting, AbslTable)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
