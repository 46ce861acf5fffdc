#include "shared/domain_connectivity.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <system_error>

#include "shared/error.hpp"

namespace towtank::connectivity {
namespace {

constexpr int kVersion = 1;

template <typename T>
hid_t h5_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  return H5T_NATIVE_INT64;
}

class File {
 public:
  File(hid_t id, std::filesystem::path name) : id_(id), name_(std::move(name)) {}
  ~File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  hid_t id() const { return id_; }
  const std::filesystem::path& name() const { return name_; }
  herr_t close() {
    const herr_t s = H5Fclose(id_);
    id_ = -1;
    return s;
  }

  void group(const std::string& g) {
    const hid_t id = H5Gcreate2(id_, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (id < 0) fail("cannot create group '" + g + "'");
    H5Gclose(id);
  }

  template <typename T>
  void write(const std::string& path, const std::vector<hsize_t>& shape, const T* data) {
    const hid_t space = H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
    const hid_t set = H5Dcreate2(id_, path.c_str(), h5_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hsize_t n = 1;
    for (hsize_t s : shape) n *= s;
    const herr_t st = set < 0 ? -1 : (n == 0 ? 0 : H5Dwrite(set, h5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data));
    if (set >= 0) H5Dclose(set);
    H5Sclose(space);
    if (st < 0) fail("cannot write '" + path + "' (disk full?)");
  }

  template <typename T>
  std::vector<T> read(const std::string& path, const std::vector<hsize_t>& expected) const {
    if (!exists(path)) fail("has no dataset '" + path + "' (not a towtank DCI file, or written by another version?)");
    const hid_t set = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> shape(static_cast<std::size_t>(std::max(H5Sget_simple_extent_ndims(space), 0)));
    H5Sget_simple_extent_dims(space, shape.data(), nullptr);
    H5Sclose(space);
    bool ok = shape.size() == expected.size();
    for (std::size_t a = 0; ok && a < shape.size(); ++a) ok = expected[a] == 0 || expected[a] == shape[a];
    hsize_t n = 1;
    for (hsize_t s : shape) n *= s;
    std::vector<T> v(ok ? n : 0);
    const herr_t st = !ok ? -1 : (n == 0 ? 0 : H5Dread(set, h5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()));
    H5Dclose(set);
    if (!ok) fail("dataset '" + path + "' has an unexpected shape");
    if (st < 0) fail("cannot read '" + path + "' (damaged file?)");
    return v;
  }

  bool exists(const std::string& path) const {
    for (std::size_t s = path.find('/', 1); s != std::string::npos; s = path.find('/', s + 1))
      if (H5Lexists(id_, path.substr(0, s).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0;
  }

  void attribute(const std::string& name, long long v) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(id_, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_INT64, &v);
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    if (st < 0) fail("cannot write attribute '" + name + "'");
  }

  void attribute(const std::string& object, const std::string& name, const std::string& v) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, v.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate_by_name(id_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = a < 0 ? -1 : H5Awrite(a, type, v.c_str());
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    if (st < 0) fail("cannot write attribute '" + name + "'");
  }

  long long int_attribute(const std::string& name) const {
    long long v = 0;
    const hid_t a = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
    const herr_t st = a < 0 ? -1 : H5Aread(a, H5T_NATIVE_INT64, &v);
    if (a >= 0) H5Aclose(a);
    if (st < 0) fail("has no attribute '" + name + "'");
    return v;
  }

  std::string text_attribute(const std::string& object, const std::string& name) const {
    if (H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "";
    const hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    std::string v(H5Tget_size(type), '\0');
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, v.size());
    H5Aread(a, mem, v.data());
    H5Tclose(mem);
    H5Tclose(type);
    H5Aclose(a);
    v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
    return v;
  }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(name_.string() + ": " + what); }

 private:
  hid_t id_;
  std::filesystem::path name_;
};

std::vector<std::int32_t> ijk_array(const std::vector<IJK>& v) {
  std::vector<std::int32_t> out;
  out.reserve(3 * v.size());
  for (const IJK& c : v) out.insert(out.end(), {c.i, c.j, c.k});
  return out;
}

std::vector<double> flat(const std::vector<CellWeights>& w) {
  std::vector<double> out;
  out.reserve(8 * w.size());
  for (const auto& a : w) out.insert(out.end(), a.begin(), a.end());
  return out;
}

void write_contents(File& f, const DomainConnectivity& d) {
  f.attribute(".", "format", "towtank-dci");
  f.attribute("version", kVersion);
  f.attribute("step", d.step);
  f.attribute("iteration", d.iteration);
  for (std::size_t g = 0; g < d.iblank.size(); ++g) {
    const std::string group = "/grid_" + std::to_string(g);
    f.group(group);
    f.attribute(group, "name", d.grid_names[g]);
    const auto& n = d.dims[g];
    std::vector<std::int32_t> ib(d.iblank[g].begin(), d.iblank[g].end());
    f.write(group + "/iblank", {hsize_t(n[2]), hsize_t(n[1]), hsize_t(n[0])}, ib.data());
    Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>::Identity();
    m.topLeftCorner<3, 3>() = d.transforms[g].rotation;
    m.topRightCorner<3, 1>() = d.transforms[g].translation;
    f.write(group + "/transform", {4, 4}, m.data());
  }
  const hsize_t R = d.receptors.size();
  std::vector<std::int32_t> grid, donor_grid;
  std::vector<IJK> ijk, donor;
  std::vector<CellWeights> w;
  std::vector<double> ratio;
  for (const Receptor& r : d.receptors) {
    ratio.push_back(r.size_ratio);
    grid.push_back(r.grid);
    donor_grid.push_back(r.donor_grid);
    ijk.push_back(r.ijk);
    donor.push_back(r.donor);
    w.push_back(r.weights);
  }
  f.group("/receptors");
  f.write("/receptors/grid", {R}, grid.data());
  f.write("/receptors/ijk", {R, 3}, ijk_array(ijk).data());
  f.write("/receptors/donor_grid", {R}, donor_grid.data());
  f.write("/receptors/donor_ijk", {R, 3}, ijk_array(donor).data());
  f.write("/receptors/weights", {R, 8}, flat(w).data());
  f.write("/receptors/size_ratio", {R}, ratio.data());
  if (d.pressure) {
    f.write("/receptors/pressure_weights", {R, 8}, flat(d.pressure->weights).data());
    f.write("/receptors/interface_z", {R}, d.pressure->interface_z.data());
    f.write("/receptors/conformed", {R}, d.pressure->conformed.data());
  }
  const hsize_t O = d.orphans.size();
  std::vector<std::int32_t> og;
  std::vector<IJK> oijk;
  std::vector<double> ox;
  for (const Orphan& o : d.orphans) {
    og.push_back(o.grid);
    oijk.push_back(o.ijk);
    ox.insert(ox.end(), {o.x[0], o.x[1], o.x[2]});
  }
  f.group("/orphans");
  f.write("/orphans/grid", {O}, og.data());
  f.write("/orphans/ijk", {O, 3}, ijk_array(oijk).data());
  f.write("/orphans/xyz", {O, 3}, ox.data());
}

std::vector<IJK> to_ijk(const std::vector<std::int32_t>& v) {
  std::vector<IJK> out(v.size() / 3);
  for (std::size_t n = 0; n < out.size(); ++n) out[n] = {v[3 * n], v[3 * n + 1], v[3 * n + 2]};
  return out;
}

std::vector<CellWeights> to_weights(const std::vector<double>& v) {
  std::vector<CellWeights> out(v.size() / 8);
  for (std::size_t n = 0; n < out.size(); ++n) std::copy(v.begin() + 8 * n, v.begin() + 8 * n + 8, out[n].begin());
  return out;
}

}  // namespace

void write_dci(const std::filesystem::path& file, const DomainConnectivity& dci) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    File f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), file);
    if (f.id() < 0) throw InputError(file.string() + ": cannot create the DCI file (is the folder writable?)");
    try {
      write_contents(f, dci);
    } catch (...) {
      f.close();
      std::filesystem::remove(tmp, ec);
      throw;
    }
    if (f.close() < 0) {
      std::filesystem::remove(tmp, ec);
      throw InputError(file.string() + ": writing the DCI failed (disk full?)");
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw InputError(file.string() + ": cannot move the DCI into place: " + ec.message());
}

DomainConnectivity read_dci(const std::filesystem::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": no such DCI file");
  if (H5Fis_hdf5(file.c_str()) <= 0) throw InputError(file.string() + ": not an HDF5 file (not a towtank DCI)");
  const File f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file);
  if (f.id() < 0) throw InputError(file.string() + ": cannot open (damaged?)");
  if (f.text_attribute(".", "format") != "towtank-dci") f.fail("its 'format' attribute is not 'towtank-dci'");
  if (f.int_attribute("version") != kVersion)
    f.fail("DCI version " + std::to_string(f.int_attribute("version")) + "; this build reads version " + std::to_string(kVersion));
  DomainConnectivity d;
  d.step = f.int_attribute("step");
  d.iteration = f.int_attribute("iteration");
  for (int g = 0; f.exists("/grid_" + std::to_string(g)); ++g) {
    const std::string group = "/grid_" + std::to_string(g);
    const hid_t set = H5Dopen2(f.id(), (group + "/iblank").c_str(), H5P_DEFAULT);
    if (set < 0) f.fail("has no dataset '" + group + "/iblank'");
    const hid_t space = H5Dget_space(set);
    hsize_t shape[3] = {0, 0, 0};
    const bool three = H5Sget_simple_extent_ndims(space) == 3;
    if (three) H5Sget_simple_extent_dims(space, shape, nullptr);
    H5Sclose(space);
    H5Dclose(set);
    if (!three) f.fail("'" + group + "/iblank' is not a 3D array");
    d.dims.push_back({int(shape[2]), int(shape[1]), int(shape[0])});
    const auto ib = f.read<std::int32_t>(group + "/iblank", {shape[0], shape[1], shape[2]});
    d.iblank.emplace_back(ib.begin(), ib.end());
    d.grid_names.push_back(f.text_attribute(group, "name"));
    const auto m = f.read<double>(group + "/transform", {4, 4});
    RigidTransform t;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) t.rotation(r, c) = m[4 * r + c];
      t.translation[r] = m[4 * r + 3];
    }
    d.transforms.push_back(t);
  }
  const auto grid = f.read<std::int32_t>("/receptors/grid", {0});
  const hsize_t R = grid.size();
  const auto ijk = to_ijk(f.read<std::int32_t>("/receptors/ijk", {R, 3}));
  const auto donor_grid = f.read<std::int32_t>("/receptors/donor_grid", {R});
  const auto donor = to_ijk(f.read<std::int32_t>("/receptors/donor_ijk", {R, 3}));
  const auto w = to_weights(f.read<double>("/receptors/weights", {R, 8}));
  const auto ratio = f.read<double>("/receptors/size_ratio", {R});
  for (std::size_t r = 0; r < R; ++r) {
    if (grid[r] < 0 || grid[r] >= int(d.iblank.size()) || donor_grid[r] < 0 || donor_grid[r] >= int(d.iblank.size()))
      f.fail("receptor " + std::to_string(r) + " names a grid that is not in the file");
    d.receptors.push_back({grid[r], ijk[r], donor_grid[r], donor[r], w[r], ratio[r]});
  }
  if (f.exists("/receptors/pressure_weights")) {
    ConformedPressure p;
    p.weights = to_weights(f.read<double>("/receptors/pressure_weights", {R, 8}));
    p.interface_z = f.read<double>("/receptors/interface_z", {R});
    p.conformed = f.read<std::uint8_t>("/receptors/conformed", {R});
    d.pressure = std::move(p);
  }
  const auto og = f.read<std::int32_t>("/orphans/grid", {0});
  const hsize_t O = og.size();
  const auto oijk = to_ijk(f.read<std::int32_t>("/orphans/ijk", {O, 3}));
  const auto ox = f.read<double>("/orphans/xyz", {O, 3});
  for (std::size_t o = 0; o < O; ++o) d.orphans.push_back({og[o], oijk[o], {ox[3 * o], ox[3 * o + 1], ox[3 * o + 2]}});
  return d;
}

}  // namespace towtank::connectivity
