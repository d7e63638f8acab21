#include "passes/analyses/DependencyGraph.h"

#include <algorithm>

#include "ir/Visitor.h"

namespace humanav::passes {

std::uint32_t DependencyGraph::intern(const PredicateKey& key) {
  std::uint32_t& id = ids_[key];
  if (id == 0) {
    nodes_.push_back(Node{key, {}, 0, false});
    id = static_cast<std::uint32_t>(nodes_.size());  // stored +1 so that 0 means "new"
  }
  return id - 1;
}

std::uint32_t DependencyGraph::find(const PredicateKey& key) const {
  const std::uint32_t* id = ids_.find(key);
  return id ? *id - 1 : kNone;
}

void DependencyGraph::observe(const ir::Statement& s) {
  if (s.kind == ir::StatementKind::Show && s.as<ir::Show>().kind == ir::ShowKind::Signature) {
    const auto& show = s.as<ir::Show>();
    nodes_[intern({show.predicate, static_cast<std::uint32_t>(show.arity), show.classical_negation})].root = true;
  }
  if (s.kind == ir::StatementKind::Rule && s.as<ir::Rule>().isFact()) {
    const ir::Literal& l = s.as<ir::Rule>().head.disjuncts[0];
    if (l.kind == ir::LiteralKind::Atom && !l.conditional) {
      intern(PredicateKey::of(l.atom));
      return;
    }
  }
  // Heads first, then every atom read, in one walk: the visitor hands head atoms before the body.
  std::vector<std::uint32_t> heads;
  bool derives = s.kind == ir::StatementKind::Rule || s.kind == ir::StatementKind::External;
  ir::visit(s, [&](const ir::Atom& a, const ir::Occurrence& o) {
    std::uint32_t id = intern(PredicateKey::of(a));
    if (o.head) {
      if (std::find(heads.begin(), heads.end(), id) == heads.end()) heads.push_back(id);
      return;
    }
    if (!derives || heads.empty()) {
      nodes_[id].root = true;  // a constraint, a weak constraint, #minimize, #show t : B, a query, a directive
      return;
    }
    for (std::uint32_t h : heads) {
      std::uint64_t key =
          (static_cast<std::uint64_t>(h) << 33) | (static_cast<std::uint64_t>(id) << 1) | (o.positive ? 1 : 0);
      if (seen_edges_.insert({key}).second) nodes_[h].edges.push_back({id, o.positive});
    }
  });
}

void DependencyGraph::finish() {
  seen_edges_.clear();
  tarjan();
}

// Iterative Tarjan (a long chain of rules must not overflow the stack).
void DependencyGraph::tarjan() {
  const std::uint32_t n = static_cast<std::uint32_t>(nodes_.size());
  std::vector<std::uint32_t> index(n, kNone), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<std::uint32_t> stack;
  struct Frame {
    std::uint32_t node;
    std::size_t edge;
  };
  std::vector<Frame> call;
  std::uint32_t next = 0;
  components_.clear();
  for (std::uint32_t start = 0; start < n; ++start) {
    if (index[start] != kNone) continue;
    call.push_back({start, 0});
    index[start] = low[start] = next++;
    stack.push_back(start);
    on_stack[start] = true;
    while (!call.empty()) {
      Frame& f = call.back();
      const Node& v = nodes_[f.node];
      if (f.edge < v.edges.size()) {
        std::uint32_t w = v.edges[f.edge++].to;
        if (index[w] == kNone) {
          index[w] = low[w] = next++;
          stack.push_back(w);
          on_stack[w] = true;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[f.node] = std::min(low[f.node], index[w]);
        }
        continue;
      }
      std::uint32_t done = f.node;
      call.pop_back();
      if (!call.empty()) low[call.back().node] = std::min(low[call.back().node], low[done]);
      if (low[done] != index[done]) continue;
      Component c;
      std::uint32_t w;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = false;
        nodes_[w].scc = static_cast<std::uint32_t>(components_.size());
        c.nodes.push_back(w);
      } while (w != done);
      components_.push_back(std::move(c));
    }
  }
  for (Component& c : components_) {
    c.recursive = c.nodes.size() > 1;
    for (std::uint32_t v : c.nodes)
      for (const Edge& e : nodes_[v].edges)
        if (nodes_[e.to].scc == nodes_[v].scc) {
          c.recursive = true;
          if (!e.positive) c.negative_cycle = true;
        }
  }
}

std::vector<bool> DependencyGraph::reachableFrom(const std::vector<std::uint32_t>& from) const {
  std::vector<bool> seen(nodes_.size(), false);
  std::vector<std::uint32_t> work;
  for (std::uint32_t v : from)
    if (v < nodes_.size() && !seen[v]) {
      seen[v] = true;
      work.push_back(v);
    }
  while (!work.empty()) {
    std::uint32_t v = work.back();
    work.pop_back();
    for (const Edge& e : nodes_[v].edges)
      if (!seen[e.to]) {
        seen[e.to] = true;
        work.push_back(e.to);
      }
  }
  return seen;
}

std::vector<std::uint32_t> DependencyGraph::roots() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].root) out.push_back(i);
  return out;
}

}  // namespace humanav::passes
