// DEM particle snapshots for ParaView: VTK XML UnstructuredGrid (.vtu), ASCII, one
// vertex cell per disc (VTK file formats, "XML File Formats", UnstructuredGrid).
#include "rockshed/report/vtk_writer.hpp"

#include "rockshed/files/output_file.hpp"

#include <fmt/format.h>

namespace rockshed::report {

std::string vtk_unstructured_grid(const dem::ParticleSnapshot& s) {
    const std::size_t n = s.x.size();
    std::string o;
    o += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n";
    o += fmt::format("<!-- rockshed DEM snapshot, t = {} s from first contact; SI units -->\n",
                     s.time);
    o += fmt::format("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n,
                     n);
    o += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
        o += fmt::format("{} {} 0\n", files::finite_or_throw(s.x[i], "x"),
                         files::finite_or_throw(s.y[i], "y"));
    o += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
         "format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
        o += fmt::format("{}\n", i);
    o += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
        o += fmt::format("{}\n", i + 1);
    o += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
        o += "1\n"; // VTK_VERTEX
    o += "</DataArray>\n</Cells>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    const auto scalars = [&](const char* name, const std::vector<double>& v) {
        o += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", name);
        for (double x : v)
            o += fmt::format("{}\n", files::finite_or_throw(x, name));
        o += "</DataArray>\n";
    };
    scalars("radius", s.radius);
    o += "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
        o += fmt::format("{} {} 0\n", files::finite_or_throw(s.vx[i], "velocity"),
                         files::finite_or_throw(s.vy[i], "velocity"));
    o += "</DataArray>\n";
    o += "<DataArray type=\"Float64\" Name=\"stress\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
        o += fmt::format("{} {} {}\n", files::finite_or_throw(s.sxx[i], "stress"),
                         files::finite_or_throw(s.syy[i], "stress"),
                         files::finite_or_throw(s.sxy[i], "stress"));
    o += "</DataArray>\n";
    scalars("mean_stress", s.mean_stress);
    o += "<DataArray type=\"Int32\" Name=\"body\" format=\"ascii\">\n";
    for (std::int32_t b : s.body)
        o += fmt::format("{}\n", b);
    o += "</DataArray>\n<DataArray type=\"Int32\" Name=\"kind\" format=\"ascii\">\n";
    for (std::int32_t k : s.kind)
        o += fmt::format("{}\n", k);
    o += "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return o;
}

} // namespace rockshed::report
