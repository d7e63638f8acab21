#include "ir/Symbol.h"

#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "absl/hash/hash.h"

namespace humanav {

// Interned strings live in large arena blocks as [uint32 length][characters]; an
// absl::flat_hash_set of record pointers finds them, looked up by string_view without building a
// record first (heterogeneous lookup). A million short distinct strings (the constants of a big
// fact file) cost ~25 MB here instead of ~90 MB with std::string nodes in a node-based hash map.
class SymbolTable {
 public:
  const char* intern(std::string_view text) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto found = records_.find(text);
    if (found != records_.end()) return *found;
    const char* record = store(text);
    records_.insert(record);
    return record;
  }

  static std::string_view view(const char* record) {
    std::uint32_t length;
    std::memcpy(&length, record, sizeof length);
    return {record + sizeof length, length};
  }

 private:
  // Hash and equality on the record's text, so that a string_view finds its record.
  struct RecordHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view text) const { return absl::Hash<std::string_view>()(text); }
    std::size_t operator()(const char* record) const { return (*this)(view(record)); }
  };
  struct RecordEq {
    using is_transparent = void;
    static std::string_view text(std::string_view t) { return t; }
    static std::string_view text(const char* record) { return view(record); }
    template <class A, class B>
    bool operator()(const A& a, const B& b) const {
      return text(a) == text(b);
    }
  };

  const char* store(std::string_view text) {
    std::size_t need = sizeof(std::uint32_t) + text.size();
    if (blocks_.empty() || used_ + need > block_size_) {
      block_size_ = std::max<std::size_t>(kBlockSize, need);
      blocks_.push_back(std::make_unique<char[]>(block_size_));
      used_ = 0;
    }
    char* record = blocks_.back().get() + used_;
    std::uint32_t length = static_cast<std::uint32_t>(text.size());
    std::memcpy(record, &length, sizeof length);
    if (!text.empty()) std::memcpy(record + sizeof length, text.data(), text.size());  // data() may be null
    used_ += need;
    return record;
  }

  static constexpr std::size_t kBlockSize = 1 << 20;
  std::mutex mutex_;
  std::vector<std::unique_ptr<char[]>> blocks_;
  std::size_t block_size_ = 0;
  std::size_t used_ = 0;
  absl::flat_hash_set<const char*, RecordHash, RecordEq> records_;
};

namespace {
SymbolTable& table() {
  static SymbolTable* instance = new SymbolTable();  // never destroyed: Symbols may outlive static dtors
  return *instance;
}
}  // namespace

Symbol Symbol::intern(std::string_view text) { return Symbol(table().intern(text)); }

}  // namespace humanav
