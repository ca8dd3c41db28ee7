#include "solver/sparsity_pattern.hpp"

#include <algorithm>

namespace zg::solver {
namespace {

int nodes_per_element(const FeSpace& s) { return s.order == 2 ? 6 : 3; }

// Lower-triangle entries (column, row >= column) of elements [from, to) and, with_edges,
// of the outer boundary's edges, bucketed by column (duplicates removed, rows sorted):
// start[c] .. start[c + 1] in rows. A tenth of the time of triplets through setFromTriplets.
struct Buckets {
  std::vector<int> start, rows;
};
Buckets bucket_entries(const FeSpace& space, int from, int to, bool with_edges) {
  const int n = space.num_dofs, npe = nodes_per_element(space);
  auto for_each_entry = [&](auto&& take) {
    int d[6];
    for (int e = from; e < to; ++e) {
      const auto& el = space.elements[e];
      for (int i = 0; i < npe; ++i) d[i] = space.dof[el[i]];
      for (int i = 0; i < npe; ++i)
        for (int j = 0; j < npe; ++j)
          if (d[i] >= 0 && d[j] >= d[i]) take(d[i], d[j]);
    }
    if (!with_edges) return;
    for (const auto& be : space.outer_edges) {
      const int nd[3] = {be.a, be.b, be.mid};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          if (nd[i] < 0 || nd[j] < 0) continue;
          const int di = space.dof[nd[i]], dj = space.dof[nd[j]];
          if (di >= 0 && dj >= di) take(di, dj);
        }
    }
  };
  Buckets b;
  std::vector<int> start(n + 1, 0);
  for_each_entry([&](int c, int) { start[c + 1]++; });
  for (int c = 0; c < n; ++c) start[c + 1] += start[c];
  std::vector<int> rows(start[n]), fill(start.begin(), start.end() - 1);
  for_each_entry([&](int c, int r) { rows[fill[c]++] = r; });
  b.start.assign(n + 1, 0);
  int nnz = 0;
  for (int c = 0; c < n; ++c) {
    const auto first = rows.begin() + start[c], last = rows.begin() + start[c + 1];
    std::sort(first, last);
    const auto u = std::unique(first, last);
    for (auto k = first; k != u; ++k) rows[nnz++] = *k;  // compacted in place (nnz <= start[c])
    b.start[c + 1] = nnz;
  }
  rows.resize(nnz);
  b.rows = std::move(rows);
  return b;
}

Eigen::SparseMatrix<double> to_matrix(int n, const std::vector<int>& outer, const std::vector<int>& rows) {
  Eigen::SparseMatrix<double> m(n, n);
  m.resizeNonZeros(static_cast<Eigen::Index>(rows.size()));
  std::copy(outer.begin(), outer.end(), m.outerIndexPtr());
  std::copy(rows.begin(), rows.end(), m.innerIndexPtr());
  std::fill(m.valuePtr(), m.valuePtr() + rows.size(), 0.0);
  return m;
}

// Where (row, col) sits in the values of m.
int find(const Eigen::SparseMatrix<double>& m, int row, int col) {
  const int* beg = m.innerIndexPtr() + m.outerIndexPtr()[col];
  const int* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
  return static_cast<int>(std::lower_bound(beg, end, row) - m.innerIndexPtr());
}

// Scatter slots of elements [from, to) by search.
void scatter_by_search(const FeSpace& space, const Eigen::SparseMatrix<double>& m, int from, int to,
                       std::vector<int>& scatter) {
  const int npe = nodes_per_element(space);
  for (int e = from; e < to; ++e) {
    const auto& el = space.elements[e];
    for (int i = 0; i < npe; ++i)
      for (int j = 0; j < npe; ++j) {
        const int di = space.dof[el[i]], dj = space.dof[el[j]];
        scatter[(static_cast<size_t>(e) * npe + i) * npe + j] = di >= 0 && dj >= 0 && di >= dj ? find(m, di, dj) : -1;
      }
  }
}

}  // namespace

std::uint64_t leading_signature(const FeSpace& space, int elements) {
  const int npe = nodes_per_element(space);
  std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint64_t>(elements);
  for (int e = 0; e < elements; ++e)
    for (int i = 0; i < npe; ++i) h = (h ^ static_cast<std::uint64_t>(space.dof[space.elements[e][i]] + 1)) * 1099511628211ull;
  return h;
}

ElementPattern element_pattern(const FeSpace& space) {
  const int ne = static_cast<int>(space.elements.size()), npe = nodes_per_element(space);
  const Buckets b = bucket_entries(space, 0, ne, true);
  ElementPattern p;
  p.pattern = to_matrix(space.num_dofs, b.start, b.rows);
  p.scatter.assign(static_cast<size_t>(ne) * npe * npe, -1);
  scatter_by_search(space, p.pattern, 0, ne, p.scatter);
  return p;
}

LeadingPattern leading_pattern(const FeSpace& space, int elements) {
  const int npe = nodes_per_element(space);
  const Buckets b = bucket_entries(space, 0, elements, false);
  LeadingPattern lp;
  lp.elements = elements;
  lp.signature = leading_signature(space, elements);
  lp.part.pattern = to_matrix(space.num_dofs, b.start, b.rows);
  lp.part.scatter.assign(static_cast<size_t>(elements) * npe * npe, -1);
  scatter_by_search(space, lp.part.pattern, 0, elements, lp.part.scatter);
  return lp;
}

ElementPattern element_pattern(const FeSpace& space, const LeadingPattern& leading) {
  const int n = space.num_dofs, ne = static_cast<int>(space.elements.size()), npe = nodes_per_element(space);
  const Eigen::SparseMatrix<double>& L = leading.part.pattern;
  const int nl = static_cast<int>(L.cols());
  if (leading.elements > ne || nl > n || leading.signature != leading_signature(space, leading.elements))
    return element_pattern(space);
  // The other elements' entries, merged column by column into the leading ones'.
  const Buckets extra = bucket_entries(space, leading.elements, ne, true);
  const int* lo = L.outerIndexPtr();
  const int* lr = L.innerIndexPtr();
  std::vector<int> outer(n + 1, 0), rows;
  rows.reserve(L.nonZeros() + extra.rows.size());
  std::vector<char> merged(n, 0);  // the column has entries of its own from the other elements
  for (int c = 0; c < n; ++c) {
    const int* a = c < nl ? lr + lo[c] : nullptr;
    const int* a_end = c < nl ? lr + lo[c + 1] : nullptr;
    const int* b = extra.rows.data() + extra.start[c];
    const int* b_end = extra.rows.data() + extra.start[c + 1];
    if (b == b_end) {
      rows.insert(rows.end(), a, a_end);
    } else {
      merged[c] = 1;
      while (a != a_end || b != b_end) {
        if (b == b_end || (a != a_end && *a < *b)) rows.push_back(*a++);
        else if (a == a_end || *b < *a) rows.push_back(*b++);
        else rows.push_back(*a++), ++b;
      }
    }
    outer[c + 1] = static_cast<int>(rows.size());
  }
  ElementPattern p;
  p.pattern = to_matrix(n, outer, rows);
  p.scatter.assign(static_cast<size_t>(ne) * npe * npe, -1);
  // The leading elements' slots: offset by their column's shift, searched in merged columns.
  for (int e = 0; e < leading.elements; ++e) {
    const auto& el = space.elements[e];
    for (int i = 0; i < npe; ++i)
      for (int j = 0; j < npe; ++j) {
        const size_t s = (static_cast<size_t>(e) * npe + i) * npe + j;
        const int at = leading.part.scatter[s];
        if (at < 0) continue;
        const int di = space.dof[el[i]], dj = space.dof[el[j]];
        p.scatter[s] = merged[dj] ? find(p.pattern, di, dj) : at - lo[dj] + outer[dj];
      }
  }
  scatter_by_search(space, p.pattern, leading.elements, ne, p.scatter);
  return p;
}

}  // namespace zg::solver
