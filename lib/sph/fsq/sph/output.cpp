#include "fsq/sph/output.hpp"

#include <stdexcept>

namespace fsq::sph {
namespace {

std::ofstream open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out.precision(17);
  return out;
}

void vtp_array(std::ofstream& out, const char* name, const Array& a, Eigen::Index n) {
  out << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) out << a[i] << (i + 1 < n ? ' ' : '\n');
  out << "</DataArray>\n";
}

}  // namespace

SeriesWriter::SeriesWriter(const std::string& path, std::size_t probes) : out_(open(path)) {
  out_ << "t,dt,mass,px,py,angular,kinetic,potential,internal,energy,wall_fx,wall_fy,max_speed,eta_"
          "left,eta_right,x_front";
  for (std::size_t k = 0; k < probes; ++k) out_ << ",p_probe" << k;
  out_ << '\n';
}

void SeriesWriter::write(const Diagnostics& d) {
  out_ << d.t << ',' << d.dt << ',' << d.mass << ',' << d.px << ',' << d.py << ',' << d.angular
       << ',' << d.kinetic << ',' << d.potential << ',' << d.internal << ',' << d.energy() << ','
       << d.wall_fx << ',' << d.wall_fy << ',' << d.max_speed << ',' << d.eta_left << ','
       << d.eta_right << ',' << d.x_front;
  for (double p : d.probe_p) out_ << ',' << p;
  out_ << '\n';
  out_.flush();
}

void write_snapshot_csv(const std::string& path, const Cloud& c) {
  auto out = open(path);
  out << "x,y,u,v,rho,p,m,gamma\n";
  for (Eigen::Index i = 0; i < c.n_fluid; ++i)
    out << c.x[i] << ',' << c.y[i] << ',' << c.u[i] << ',' << c.v[i] << ',' << c.rho[i] << ','
        << c.p[i] << ',' << c.m[i] << ',' << c.gamma[i] << '\n';
}

void write_snapshot_vtp(const std::string& path, const Cloud& c, double t) {
  auto out = open(path);
  const Eigen::Index n = c.n_fluid;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
      << "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
         "format=\"ascii\">"
      << t << "</DataArray></FieldData>\n"
      << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) out << c.x[i] << ' ' << c.y[i] << " 0\n";
  out << "</DataArray>\n</Points>\n<Verts>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) out << i << (i + 1 < n ? ' ' : '\n');
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) out << i + 1 << (i + 1 < n ? ' ' : '\n');
  out << "</DataArray>\n</Verts>\n<PointData Scalars=\"p\">\n";
  out << "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) out << c.u[i] << ' ' << c.v[i] << " 0\n";
  out << "</DataArray>\n";
  vtp_array(out, "p", c.p, n);
  vtp_array(out, "rho", c.rho, n);
  vtp_array(out, "gamma", c.gamma, n);
  out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace fsq::sph
