#include "solver/local_correction.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <numeric>

namespace zg::solver {

LocalCorrection::LocalCorrection(const Eigen::SparseMatrix<double>& P, LocalCorrectionOptions o) : opt_(o) {
  const int n = static_cast<int>(P.cols());
  std::vector<int> count(n + 1, 0);
  for (int c = 0; c < n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, c); it; ++it)
      if (it.row() != c) count[it.row()]++, count[c]++;
  start_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) start_[i + 1] = start_[i] + count[i];
  adjacent_.resize(start_[n]);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int c = 0; c < n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, c); it; ++it)
      if (it.row() != c) adjacent_[fill[it.row()]++] = c, adjacent_[fill[c]++] = static_cast<int>(it.row());
}

std::vector<int> LocalCorrection::select(const Eigen::VectorXd& R) const {
  const int n = static_cast<int>(R.size());
  const size_t cap = static_cast<size_t>(opt_.max_share * n);
  const double total = R.squaredNorm();
  // Entries below (1 - fraction) ||R||^2 / n hold less than 1 - fraction of it together:
  // the share is found among the others, sorted.
  const double floor = (1 - opt_.fraction) * total / std::max(n, 1);
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
    if (R[i] * R[i] >= floor) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(R[a]) > std::abs(R[b]); });
  std::vector<char> in(n, 0);
  std::vector<int> set;
  double held = 0;
  for (size_t k = 0; k < order.size() && held < opt_.fraction * total; ++k) {
    held += R[order[k]] * R[order[k]];
    in[order[k]] = 1;
    set.push_back(order[k]);
    if (set.size() > cap) return {};
  }
  for (int ring = 0; ring < opt_.rings; ++ring) {
    const size_t end = set.size();
    for (size_t k = 0; k < end; ++k)
      for (int j = start_[set[k]]; j < start_[set[k] + 1]; ++j)
        if (!in[adjacent_[j]]) in[adjacent_[j]] = 1, set.push_back(adjacent_[j]);
    if (set.size() > cap) return {};
  }
  std::sort(set.begin(), set.end());
  return set;
}

bool LocalCorrection::step(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& R, const std::vector<int>& set,
                           Eigen::VectorXd& dx) {
  const int m = static_cast<int>(set.size());
  std::vector<int> local(K.cols(), -1);
  for (int i = 0; i < m; ++i) local[set[i]] = i;
  std::vector<Eigen::Triplet<double>> trip;
  for (int i = 0; i < m; ++i)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, set[i]); it; ++it)
      if (const int r = local[it.row()]; r >= 0) trip.emplace_back(std::max(r, i), std::min(r, i), it.value());
  Eigen::SparseMatrix<double> Ks(m, m);
  Ks.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> f(Ks);
  if (f.info() != Eigen::Success) return false;
  Eigen::VectorXd rs(m);
  for (int i = 0; i < m; ++i) rs[i] = -R[set[i]];
  const Eigen::VectorXd ds = f.solve(rs);
  dx.setZero(R.size());
  for (int i = 0; i < m; ++i) dx[set[i]] = ds[i];
  return true;
}

}  // namespace zg::solver
