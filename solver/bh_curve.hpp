// A soft-magnetic B-H curve: H(B) through a monotone cubic (Fritsch-Carlson) interpolation
// of the table, extended past the last point with dB/dH = mu0 (the material is saturated;
// only the vacuum part of B keeps growing).
//
// Why interpolate H(B) monotonically: the Newton Jacobian's material tangent is
// dH/dB = nu + 2 b^2 dnu/d(b^2). A monotone, C1 H(B) keeps it positive and continuous, so
// the Jacobian stays symmetric positive definite (Cholesky applies) and Newton converges
// quadratically. nu(b^2) = H(b)/b follows from it.
#pragma once
#include <array>
#include <vector>

namespace zg::solver {

class BHCurve {
 public:
  // B in tesla, H in A/m, both strictly increasing; (0, 0) is prepended if absent.
  // Throws std::invalid_argument naming the offending row.
  BHCurve(std::vector<double> B, std::vector<double> H);

  double H(double b) const;      // |H| for |B| = b >= 0
  double dHdB(double b) const;
  void H_and_slope(double b, double& h, double& dhdb) const;  // both, from one segment search
  double energy(double b) const;  // stored energy density int_0^b H db' (J/m^3)
  // Reluctivity nu = H/b and its derivative with respect to b^2.
  void reluctivity(double b2, double& nu, double& dnu_db2) const;

  const std::vector<double>& B_table() const { return B_; }
  const std::vector<double>& H_table() const { return H_; }

 private:
  int segment(double b) const;         // the table segment holding b: bucketed
  int search_segment(double b) const;  // the same by binary search
  static constexpr int kBuckets = 64;  // equal parts of [0, the last B]
  std::vector<double> B_, H_, slope_, energy_at_;
  std::array<int, kBuckets> bucket_first_{};  // the segment holding each bucket's start
  double bucket_scale_ = 0;
};

}  // namespace zg::solver
