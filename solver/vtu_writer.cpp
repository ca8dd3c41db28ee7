#include "solver/vtu_writer.hpp"

#include <cmath>
#include <iomanip>

namespace zg::solver {

void centroid_flux_density(const MagnetostaticSystem& sys, const std::vector<double>& A, int e,
                           double& Br, double& Bz) {
  double r, z;
  sys.flux_density(e, A, 1.0 / 3, 1.0 / 3, Br, Bz, r, z);
}

void write_vtu(std::ostream& out, const MagnetostaticSystem& sys, const Eigen::VectorXd& x,
               const std::vector<CellTag>& tags) {
  const FeSpace& s = sys.space();
  const std::vector<double> Af = sys.field_values(x);
  const int npe = s.order == 1 ? 3 : 6;
  const size_t ne = s.elements.size();
  static const int loc[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  out << std::setprecision(10);
  // Points are written per element, as each element sees them: an element at a periodic end,
  // or one that wraps in a sliding band, shares nodes with elements a period away.
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << ne * npe << "\" NumberOfCells=\"" << ne << "\">\n";
  out << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  std::vector<double> pr, av;
  pr.reserve(ne * npe), av.reserve(ne * npe);
  for (size_t e = 0; e < ne; ++e)
    for (int i = 0; i < npe; ++i) {
      mesh::Point p = s.corners[e][i < 3 ? i : 0];
      if (i >= 3) {
        const auto& a = s.corners[e][loc[i - 3][0]];
        const auto& b = s.corners[e][loc[i - 3][1]];
        p = {0.5 * (a.r + b.r), 0.5 * (a.z + b.z)};
      }
      out << p.r << ' ' << p.z << " 0\n";
      pr.push_back(p.r);
      av.push_back(s.local_sign[e][i] * Af[s.elements[e][i]]);
    }
  out << "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (size_t k = 0; k < ne * npe; ++k) out << k << ((k + 1) % npe ? ' ' : '\n');
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << (e + 1) * npe << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << (npe == 3 ? 5 : 22) << '\n';
  out << "</DataArray>\n</Cells>\n";
  out << "<PointData Scalars=\"A_Wb_per_m\">\n<DataArray type=\"Float64\" Name=\"A_Wb_per_m\" format=\"ascii\">\n";
  for (double a : av) out << a << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"flux_2pi_rA_Wb\" format=\"ascii\">\n";
  for (size_t k = 0; k < av.size(); ++k) out << 2 * M_PI * pr[k] * av[k] << '\n';
  out << "</DataArray>\n</PointData>\n<CellData Vectors=\"B_T\">\n";
  std::vector<double> br(ne), bz(ne), hr(ne), hz(ne);
  for (size_t e = 0; e < ne; ++e) {
    centroid_flux_density(sys, Af, static_cast<int>(e), br[e], bz[e]);
    const auto mp = evaluate(sys.physics_of_element(static_cast<int>(e)).law, br[e], bz[e]);
    hr[e] = mp.Hr, hz[e] = mp.Hz;
  }
  out << "<DataArray type=\"Float64\" Name=\"B_T\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << br[e] << ' ' << bz[e] << " 0\n";
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"Bmag_T\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << std::hypot(br[e], bz[e]) << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"H_A_per_m\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (size_t e = 0; e < ne; ++e) out << hr[e] << ' ' << hz[e] << " 0\n";
  out << "</DataArray>\n";
  for (const auto& t : tags) {
    out << "<DataArray type=\"Int32\" Name=\"" << t.name << "\" format=\"ascii\">\n";
    for (int v : t.values) out << v << '\n';
    out << "</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace zg::solver
