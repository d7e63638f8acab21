// The predicate dependency graph: an edge from every predicate a rule derives to every predicate
// its body (or a condition, an aggregate element) reads, positive or negative (under `not`), the
// strongly connected components (Tarjan), and the "roots": the predicates that constraints, weak
// constraints, #minimize, #show, queries and directives read, from which everything a program
// needs is reachable.
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "passes/analyses/Predicates.h"

namespace humanav::passes {

class DependencyGraph : public Analysis {
 public:
  struct Edge {
    std::uint32_t to = 0;
    bool positive = true;
  };
  struct Node {
    PredicateKey key;
    std::vector<Edge> edges;  // what this predicate's rules read
    std::uint32_t scc = 0;    // index into components()
    bool root = false;        // read by a constraint, a weak constraint, #minimize, #show, a query, a directive
  };
  struct Component {
    std::vector<std::uint32_t> nodes;
    bool recursive = false;       // more than one node, or a node that reads itself
    bool negative_cycle = false;  // a negative edge inside: the program is not stratified here
  };

  void observe(const ir::Statement& statement) override;
  void finish() override;

  std::size_t size() const { return nodes_.size(); }
  const Node& node(std::uint32_t i) const { return nodes_[i]; }
  // The node of a predicate, or kNone.
  std::uint32_t find(const PredicateKey& key) const;
  static constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);
  // Components in reverse topological order (a component only reads components before it).
  const std::vector<Component>& components() const { return components_; }
  // Every node reachable from `from` (following edges), as a bit per node.
  std::vector<bool> reachableFrom(const std::vector<std::uint32_t>& from) const;
  // The roots (see above).
  std::vector<std::uint32_t> roots() const;

 private:
  std::uint32_t intern(const PredicateKey& key);
  void tarjan();

  PredicateMap<std::uint32_t> ids_;
  std::vector<Node> nodes_;
  std::vector<Component> components_;
  struct EdgeKey {
    std::uint64_t v;
    bool operator==(const EdgeKey& o) const { return v == o.v; }
  };
  struct EdgeKeyHash {
    std::size_t operator()(const EdgeKey& k) const noexcept { return std::hash<std::uint64_t>()(k.v); }
  };
  std::unordered_set<EdgeKey, EdgeKeyHash> seen_edges_;
};

}  // namespace humanav::passes
