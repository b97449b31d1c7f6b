#include "scenarios/observers/recording/mat_file.h"

#include <hdf5.h>
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <stdexcept>
#include <type_traits>

namespace forcesim::scenarios::recording {
namespace {

static_assert(std::is_same_v<hid_t, MatFile::Node>, "MatFile::Node holds an hid_t");
static_assert(sizeof(hobj_ref_t) == sizeof(std::uint64_t), "a reference fits the text table");

constexpr hsize_t kUserBlock = 512;  // MATLAB's: the MAT header, then HDF5's superblock

// The MAT header of a v7.3 file: 116 bytes of text, 8 of subsystem offset, the version 0x0200
// and the endian indicator "IM" (little-endian writer), as MATLAB and matio write it.
void WriteMatHeader(const std::string& path) {
  char header[128];
  std::memset(header, ' ', sizeof header);
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%a %b %d %H:%M:%S %Y", std::gmtime(&now));
  const std::string text =
      std::string("MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: ") + when + " HDF5 schema 1.00 .";
  std::memcpy(header, text.data(), std::min<size_t>(text.size(), 116));
  std::memset(header + 116, 0, 8);
  header[124] = 0x00;  // version 0x0200, little-endian
  header[125] = 0x02;
  header[126] = 'I';
  header[127] = 'M';
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (!f || std::fwrite(header, 1, sizeof header, f) != sizeof header || std::fclose(f) != 0)
    throw std::runtime_error(path + ": cannot write the MAT header");
}

// A scalar string attribute (MATLAB_class) or a scalar int32 one (MATLAB_int_decode).
bool SetStringAttribute(hid_t node, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(node, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, value.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

bool SetIntAttribute(hid_t node, const char* name, int value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(node, name, H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, H5T_NATIVE_INT, &value) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  return ok;
}

// MATLAB_fields: the struct's field names, a vector of variable-length char sequences.
bool SetFieldNames(hid_t group, const std::vector<std::string>& names) {
  if (H5Aexists(group, "MATLAB_fields") > 0) H5Adelete(group, "MATLAB_fields");
  if (names.empty()) return true;  // a struct without fields yet
  std::vector<hvl_t> seq(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    seq[i].len = names[i].size();
    seq[i].p = const_cast<char*>(names[i].data());
  }
  const hid_t type = H5Tvlen_create(H5T_C_S1);
  const hsize_t n = names.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attr = H5Acreate2(group, "MATLAB_fields", type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, seq.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

}  // namespace

MatFile::MatFile(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are this class's exceptions, not HDF5's prints
  const hid_t create = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_userblock(create, kUserBlock);
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  // A metadata cache that holds the run's few thousand objects: HDF5's default (2 MB, adaptive)
  // evicts and rereads them while the channels are made, which doubled the cost of an empty run.
  H5AC_cache_config_t cache;
  cache.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  H5Pget_mdc_config(access, &cache);
  cache.set_initial_size = true;
  cache.initial_size = 32 << 20;
  cache.min_size = 16 << 20;
  cache.max_size = 64 << 20;
  cache.incr_mode = H5C_incr__off;
  cache.flash_incr_mode = H5C_flash_incr__off;
  cache.decr_mode = H5C_decr__off;
  H5Pset_mdc_config(access, &cache);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, create, access);
  H5Pclose(access);
  H5Pclose(create);
  if (file_ < 0) throw std::runtime_error(path + ": cannot create the MAT file");
  root_ = H5Gopen2(file_, "/", H5P_DEFAULT);
  open_.push_back(root_);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  WriteMatHeader(path);
}

MatFile::~MatFile() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
  }
}

void MatFile::Require() const {
  if (closed_) throw std::logic_error(path_ + ": MAT file used after Close()");
}

void MatFile::Check(bool ok, const std::string& what) const {
  if (!ok) throw std::runtime_error(path_ + ": cannot write " + what);
}

MatFile::Node MatFile::AddStruct(Node parent, const std::string& name) {
  Require();
  const hid_t group = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  Check(group >= 0 && SetStringAttribute(group, "MATLAB_class", "struct"), name);
  open_.push_back(group);
  fields_[group];
  if (parent != root_) fields_[parent].push_back(name);
  return group;
}

MatFile::Node MatFile::CreateTextDataset(Node parent, const std::string& name, const std::string& text) {
  std::vector<uint16_t> units(text.begin(), text.end());
  for (size_t i = 0; i < text.size(); ++i) units[i] = static_cast<unsigned char>(text[i]);
  const hsize_t dims[2] = {units.size(), 1};  // MATLAB [1 x n]
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set = H5Dcreate2(parent, name.c_str(), H5T_STD_U16LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool ok =
      set >= 0 && (units.empty() || H5Dwrite(set, H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, units.data()) >= 0);
  ok = ok && SetStringAttribute(set, "MATLAB_class", "char") && SetIntAttribute(set, "MATLAB_int_decode", 2);
  H5Sclose(space);
  Check(ok, name);
  return set;
}

bool MatFile::LinkShared(Node parent, const std::string& name, const std::string& key) {
  const auto it = shared_.find(key);
  if (it == shared_.end()) return false;
  Check(H5Lcreate_hard(file_, it->second.c_str(), parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0, name);
  if (fields_.count(parent)) fields_[parent].push_back(name);
  return true;
}

void MatFile::Share(Node parent, const std::string& name, const std::string& key) {
  char path[1024];
  const hid_t set = H5Dopen2(parent, name.c_str(), H5P_DEFAULT);
  if (set >= 0 && H5Iget_name(set, path, sizeof path) > 0) shared_.emplace(key, path);
  if (set >= 0) H5Dclose(set);
}

void MatFile::AddText(Node parent, const std::string& name, const std::string& text) {
  Require();
  const std::string key = "char:" + text;
  if (LinkShared(parent, name, key)) return;
  H5Dclose(CreateTextDataset(parent, name, text));
  if (fields_.count(parent)) fields_[parent].push_back(name);
  Share(parent, name, key);
}

void MatFile::AddTextCell(Node parent, const std::string& name, const std::vector<std::string>& texts) {
  Require();
  std::string key = "cell:";
  for (const std::string& t : texts) key += t + '\x1f';
  if (LinkShared(parent, name, key)) return;
  AddUnsharedTextCell(parent, name, texts);
  Share(parent, name, key);
}

void MatFile::AddUnsharedTextCell(Node parent, const std::string& name, const std::vector<std::string>& texts) {
  if (refs_ < 0) {
    refs_ = H5Gcreate2(file_, "#refs#", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    Check(refs_ >= 0, "#refs#");
    open_.push_back(refs_);
  }
  std::vector<hobj_ref_t> refs(texts.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    auto known = text_refs_.find(texts[i]);  // each text once: cells share their elements
    if (known == text_refs_.end()) {
      const std::string element = "e" + std::to_string(text_refs_.size());
      H5Dclose(CreateTextDataset(refs_, element, texts[i]));
      hobj_ref_t ref;
      Check(H5Rcreate(&ref, refs_, element.c_str(), H5R_OBJECT, -1) >= 0, name + " (a reference)");
      known = text_refs_.emplace(texts[i], ref).first;
    }
    refs[i] = known->second;
  }
  const hsize_t dims[2] = {1, texts.size()};  // MATLAB [n x 1], as robometry writes its cells
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set = H5Dcreate2(parent, name.c_str(), H5T_STD_REF_OBJ, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool ok =
      set >= 0 && (refs.empty() || H5Dwrite(set, H5T_STD_REF_OBJ, H5S_ALL, H5S_ALL, H5P_DEFAULT, refs.data()) >= 0);
  ok = ok && SetStringAttribute(set, "MATLAB_class", "cell");
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  Check(ok, name);
  if (fields_.count(parent)) fields_[parent].push_back(name);
}

void MatFile::ReplaceTextCell(Node parent, const std::string& name, const std::vector<std::string>& texts) {
  Require();
  if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0) {
    Check(H5Ldelete(parent, name.c_str(), H5P_DEFAULT) >= 0, name);
    auto& names = fields_[parent];
    for (auto it = names.begin(); it != names.end(); ++it)
      if (*it == name) {
        names.erase(it);
        fields_written_[parent] = static_cast<std::size_t>(-1);  // rewritten at the next flush
        break;
      }
  }
  AddUnsharedTextCell(parent, name, texts);  // replaced again later: a link of its own
}

void MatFile::AddRow(Node parent, const std::string& name, const std::vector<double>& values) {
  Require();
  const hsize_t dims[2] = {values.size(), 1};  // MATLAB [1 x n]
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set = H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool ok = set >= 0 &&
            (values.empty() || H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  ok = ok && SetStringAttribute(set, "MATLAB_class", "double");
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  Check(ok, name);
  if (fields_.count(parent)) fields_[parent].push_back(name);
}

MatFile::Node MatFile::AddGrowingMatrix(Node parent, const std::string& name, int rows, int chunk_samples,
                                        int deflate_level) {
  Require();
  const hsize_t dims[2] = {0, static_cast<hsize_t>(rows)};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(rows)};
  const hsize_t chunk[2] = {static_cast<hsize_t>(chunk_samples), static_cast<hsize_t>(rows)};
  const hid_t space = H5Screate_simple(2, dims, max_dims);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(props, 2, chunk);
  H5Pset_fill_time(props, H5D_FILL_TIME_NEVER);  // every sample is written: no zeros first
  if (deflate_level > 0) {                       // the pipeline Append() applies itself
    H5Pset_shuffle(props);
    H5Pset_deflate(props, static_cast<unsigned>(deflate_level));
  }
  const hid_t access = H5Pcreate(H5P_DATASET_ACCESS);
  H5Pset_chunk_cache(access, 0, 0, 1.0);  // whole chunks are written directly: no cache
  const hid_t set = H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, access);
  H5Pclose(access);
  H5Pclose(props);
  H5Sclose(space);
  Check(set >= 0 && SetStringAttribute(set, "MATLAB_class", "double"), name);
  open_.push_back(set);
  growing_[set] = Growing{static_cast<std::size_t>(rows), static_cast<std::size_t>(chunk_samples), deflate_level, 0};
  if (fields_.count(parent)) fields_[parent].push_back(name);
  return set;
}

// One chunk through HDF5's shuffle and deflate filters, done here (the same bytes the filters
// write: byte b of every double together, then a zlib stream) and written as it is.
void MatFile::Append(Node matrix, const double* values, std::size_t samples) {
  Require();
  if (samples == 0) return;
  Growing& g = growing_.at(matrix);
  if (samples > g.chunk_samples || g.samples % g.chunk_samples != 0)
    throw std::logic_error(path_ + ": an append is one chunk, and only the last may be short");
  const std::size_t doubles = g.chunk_samples * g.rows, bytes = doubles * sizeof(double);
  const void* data = values;
  if (samples < g.chunk_samples) {  // the short last chunk, padded (beyond the extent: never read)
    chunk_.assign(doubles, 0.0);
    std::memcpy(chunk_.data(), values, samples * g.rows * sizeof(double));
    data = chunk_.data();
  }
  std::size_t size = bytes;
  if (g.deflate_level > 0) {
    shuffled_.resize(bytes);
    const unsigned char* in = static_cast<const unsigned char*>(data);
    for (std::size_t b = 0; b < sizeof(double); ++b)
      for (std::size_t i = 0; i < doubles; ++i) shuffled_[b * doubles + i] = in[i * sizeof(double) + b];
    uLongf packed = compressBound(bytes);
    compressed_.resize(packed);
    Check(compress2(compressed_.data(), &packed, shuffled_.data(), bytes, g.deflate_level) == Z_OK,
          "a compressed chunk");
    data = compressed_.data();
    size = packed;
  }
  const hsize_t grown[2] = {g.samples + samples, g.rows};
  const hsize_t offset[2] = {g.samples, 0};
  Check(H5Dset_extent(matrix, grown) >= 0 && H5Dwrite_chunk(matrix, H5P_DEFAULT, 0, offset, size, data) >= 0,
        "appended samples");
  g.samples += samples;
}

void MatFile::SetTextsAttribute(Node node, const std::string& name, const std::vector<std::string>& texts) {
  Require();
  std::vector<const char*> c_texts;
  for (const std::string& t : texts) c_texts.push_back(t.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hsize_t n = texts.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attr = H5Acreate2(node, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, c_texts.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  Check(ok, name + " (an attribute)");
}

void MatFile::Link(Node parent, const std::string& name, Node target) {
  Require();
  char target_path[1024];
  Check(H5Iget_name(target, target_path, sizeof target_path) > 0, name);
  Check(H5Lcreate_hard(file_, target_path, parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0, name);
  if (fields_.count(parent)) fields_[parent].push_back(name);
}

void MatFile::WriteFieldLists() {
  for (auto& [group, names] : fields_)
    if (names.size() != fields_written_[group]) {
      Check(SetFieldNames(group, names), "a struct's field names");
      fields_written_[group] = names.size();
    }
}

void MatFile::Flush() {
  Require();
  WriteFieldLists();
  Check(H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0, "the file (flush)");
}

void MatFile::Close() {
  if (closed_) return;
  bool ok = true;
  try {
    Flush();
  } catch (const std::runtime_error&) {
    ok = false;
  }
  for (auto it = open_.rbegin(); it != open_.rend(); ++it) {
    const H5I_type_t type = H5Iget_type(*it);
    ok &= (type == H5I_GROUP ? H5Gclose(*it) : H5Dclose(*it)) >= 0;
  }
  ok &= H5Fclose(file_) >= 0;
  closed_ = true;
  if (!ok) throw std::runtime_error(path_ + ": cannot write the MAT file (disk full?)");
}

}  // namespace forcesim::scenarios::recording
