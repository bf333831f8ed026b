#include "core/npz.h"

#include <zip.h>

#include <cctype>
#include <cstring>

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"

namespace strider {
namespace {

size_t dtype_itemsize(const std::string& dtype, const std::string& context) {
  if (dtype.size() < 3) fail({context}, "unsupported dtype '" + dtype + "'");
  char kind = dtype[1];
  size_t n = 0;
  for (size_t i = 2; i < dtype.size(); ++i) {
    if (!std::isdigit((unsigned char)dtype[i])) fail({context}, "unsupported dtype '" + dtype + "'");
    n = n * 10 + size_t(dtype[i] - '0');
    if (n > (1u << 20)) fail({context}, "unsupported dtype '" + dtype + "': items of over 1 MB");
  }
  // A zero-size item ('<U0', '|V0') holds nothing: no array strider reads is made of them.
  if (n == 0) fail({context}, "unsupported dtype '" + dtype + "': items of zero bytes");
  if (kind == 'U') return 4 * n;
  return n;
}

template <typename T>
NpyArray make_array(const std::vector<T>& values, std::vector<size_t> shape, const char* dtype) {
  NpyArray a;
  a.dtype = dtype;
  a.shape = std::move(shape);
  const auto* src = reinterpret_cast<const uint8_t*>(values.data());
  a.bytes.assign(src, src + values.size() * sizeof(T));
  return a;
}

std::string shape_string(const std::vector<size_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    s += std::to_string(shape[i]);
    if (shape.size() == 1 || i + 1 < shape.size()) s += ",";
    if (i + 1 < shape.size()) s += " ";
  }
  return s + ")";
}

// Finds the value text of 'key': in a numpy header dict.
std::string header_value(const std::string& header, const std::string& key, const std::string& context) {
  size_t k = header.find("'" + key + "'");
  if (k == std::string::npos) fail({context}, "npy header lacks '" + key + "'");
  size_t colon = header.find(':', k);
  size_t start = colon + 1;
  while (start < header.size() && header[start] == ' ') ++start;
  size_t end = start;
  if (header[start] == '(')
    end = header.find(')', start) + 1;
  else if (header[start] == '\'')
    end = header.find('\'', start + 1) + 1;
  else
    end = header.find_first_of(",}", start);
  if (end == std::string::npos || end <= start) fail({context}, "malformed npy header");
  return header.substr(start, end - start);
}

}  // namespace

size_t NpyArray::size() const {
  size_t n = 1;
  for (size_t d : shape) n *= d;
  return n;
}

std::vector<double> NpyArray::to_doubles(const std::string& context) const {
  size_t n = size();
  std::vector<double> out(n);
  auto copy = [&](auto tag) {
    using T = decltype(tag);
    if (bytes.size() < n * sizeof(T)) fail({context}, "array data is truncated");
    for (size_t i = 0; i < n; ++i) {
      T v;
      std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
      out[i] = double(v);
    }
  };
  if (dtype == "<f4")
    copy(float{});
  else if (dtype == "<f8")
    copy(double{});
  else if (dtype == "<i4")
    copy(int32_t{});
  else if (dtype == "<i8")
    copy(int64_t{});
  else if (dtype == "<u4")
    copy(uint32_t{});
  else if (dtype == "<u8")
    copy(uint64_t{});
  else if (dtype == "|u1" || dtype == "|b1")
    copy(uint8_t{});
  else if (dtype == "|i1")
    copy(int8_t{});
  else
    fail({context}, "expected a numeric array, found dtype '" + dtype + "'");
  return out;
}

std::string NpyArray::to_string(const std::string& context) const {
  if (dtype.size() > 2 && dtype[1] == 'U') {
    std::string s;
    for (size_t i = 0; i + 4 <= bytes.size(); i += 4) {
      uint32_t c;
      std::memcpy(&c, bytes.data() + i, 4);
      if (c == 0) break;
      s += c < 128 ? char(c) : '?';
    }
    return s;
  }
  if (dtype.size() > 2 && dtype[1] == 'S') {
    std::string s(bytes.begin(), bytes.end());
    return s.substr(0, s.find('\0'));
  }
  fail({context}, "expected a string array, found dtype '" + dtype + "'");
}

NpyArray npy_float32(const std::vector<float>& v, std::vector<size_t> s) { return make_array(v, std::move(s), "<f4"); }
NpyArray npy_float64(const std::vector<double>& v, std::vector<size_t> s) { return make_array(v, std::move(s), "<f8"); }
NpyArray npy_int32(const std::vector<int32_t>& v, std::vector<size_t> s) { return make_array(v, std::move(s), "<i4"); }
NpyArray npy_uint8(const std::vector<uint8_t>& v, std::vector<size_t> s) { return make_array(v, std::move(s), "|u1"); }
NpyArray npy_scalar(double value) { return make_array(std::vector<double>{value}, {}, "<f8"); }

NpyArray npy_string(const std::string& value) {
  std::vector<uint32_t> chars(value.begin(), value.end());
  if (chars.empty()) chars.push_back(0);
  NpyArray a = make_array(chars, {}, "");
  a.dtype = "<U" + std::to_string(chars.size());
  return a;
}

std::string encode_npy(const NpyArray& a) {
  std::string header = "{'descr': '" + a.dtype + "', 'fortran_order': False, 'shape': " + shape_string(a.shape) + ", }";
  // magic(6) + version(2) + len(2) + header, padded with spaces to 64 bytes, ending '\n'.
  size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  uint16_t len = uint16_t(header.size());
  out += char(len & 0xff);
  out += char(len >> 8);
  out += header;
  out.append(reinterpret_cast<const char*>(a.bytes.data()), a.bytes.size());
  return out;
}

namespace {

// An .npy header parsed: the array without its bytes, where they start, and
// how many there are (objects: a pickle of whatever length follows).
struct NpyHeader {
  NpyArray array;
  size_t data_offset = 0, data_bytes = 0;
  bool objects = false;
};

// Parses the header at the front of `b`. `data_available` bounds the values
// a shape may declare: the bytes after the header (decode_npy), or what the
// archive entry declares (read_npz, before the entry is inflated).
NpyHeader parse_npy_header(const std::vector<uint8_t>& b, size_t data_available, const std::string& context) {
  if (b.size() < 10 || std::memcmp(b.data(), "\x93NUMPY", 6) != 0) fail({context}, "not a .npy array (bad magic)");
  int major = b[6];
  size_t header_len, offset;
  if (major == 1) {
    header_len = b[8] | (size_t(b[9]) << 8);
    offset = 10;
  } else {
    if (b.size() < 12) fail({context}, "truncated .npy header");
    header_len = b[8] | (size_t(b[9]) << 8) | (size_t(b[10]) << 16) | (size_t(b[11]) << 24);
    offset = 12;
  }
  if (offset + header_len > b.size()) fail({context}, "truncated .npy header");
  std::string header(b.begin() + long(offset), b.begin() + long(offset + header_len));
  NpyArray a;
  std::string descr = header_value(header, "descr", context);
  a.dtype = descr.substr(1, descr.size() - 2);
  if (a.dtype.size() >= 2 && a.dtype[0] == '=') a.dtype[0] = '<';
  if (a.dtype[0] == '>') fail({context}, "big-endian arrays are not supported");
  if (header_value(header, "fortran_order", context) != "False")
    fail({context}, "Fortran-order arrays are not supported; save with np.ascontiguousarray");
  std::string shape = header_value(header, "shape", context);

  std::string dims = shape.substr(1, shape.size() - 2);  // named: the tokens view into it
  // Each dimension non-negative and their product no more values than the
  // bytes present: checked step by step, so a product that would overflow fails too.
  // Objects ('|O', numpy.save with allow_pickle) are a pickle, read only by
  // core/pickle.h's restricted reader; each takes at least a byte of it.
  const bool objects = a.dtype == "|O";
  const size_t itemsize = objects ? 1 : dtype_itemsize(a.dtype, context), available = data_available;
  size_t values = 1;
  for (auto tok : split_tokens(dims, true)) {
    const long long d = parse_int(tok, {context, 0, "shape"});
    if (d < 0) fail({context, 0, "shape"}, "expected non-negative dimensions, found " + std::string(tok));
    if (d != 0 && values > available / itemsize / size_t(d))
      fail({context, 0, "shape"}, "declares more values than the file holds (" + std::to_string(available) + " bytes of data)");
    values *= size_t(d);
    a.shape.push_back(size_t(d));
  }
  NpyHeader h;
  h.data_offset = offset + header_len;
  h.data_bytes = values * itemsize;
  h.objects = objects;
  h.array = std::move(a);
  return h;
}

// The bytes of an .npy header at the front of an entry: the magic, the
// version's length field and the header it gives (0 when `b` is too short to say).
size_t npy_header_bytes(const std::vector<uint8_t>& b) {
  if (b.size() < 12) return 0;
  return b[6] == 1 ? 10 + (b[8] | (size_t(b[9]) << 8))
                   : 12 + (b[8] | (size_t(b[9]) << 8) | (size_t(b[10]) << 16) | (size_t(b[11]) << 24));
}

}  // namespace

NpyArray decode_npy(const std::vector<uint8_t>& b, const std::string& context) {
  NpyHeader h = parse_npy_header(b, b.size() - std::min(b.size(), npy_header_bytes(b)), context);
  NpyArray a = std::move(h.array);
  if (h.objects) {
    a.bytes.assign(b.begin() + long(h.data_offset), b.end());
    return a;
  }
  if (b.size() - h.data_offset < h.data_bytes)
    fail({context}, "array data is truncated: expected " + std::to_string(h.data_bytes) + " bytes");
  a.bytes.assign(b.begin() + long(h.data_offset), b.begin() + long(h.data_offset + h.data_bytes));
  return a;
}

void write_npz(const std::filesystem::path& path, const NpzArchive& arrays, bool compress) {
  AtomicOutput out(path);
  int err = 0;
  zip_t* zip = zip_open(out.temp().c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!zip) fail({path.string()}, "cannot create zip archive");
  std::vector<std::string> buffers;  // must outlive zip_close
  buffers.reserve(arrays.size());
  for (const auto& [name, array] : arrays) {
    buffers.push_back(encode_npy(array));
    const std::string& buf = buffers.back();
    zip_source_t* src = zip_source_buffer(zip, buf.data(), buf.size(), 0);
    zip_int64_t idx = src ? zip_file_add(zip, (name + ".npy").c_str(), src, ZIP_FL_OVERWRITE) : -1;
    if (idx < 0) {
      if (src) zip_source_free(src);
      zip_discard(zip);
      fail({path.string(), 0, name}, "cannot add array to archive");
    }
    zip_set_file_compression(zip, zip_uint64_t(idx), compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
    // A fixed timestamp (1980-01-01, zip's epoch) so the same arrays give the
    // same bytes whenever they are written.
    zip_file_set_mtime(zip, zip_uint64_t(idx), 315532800, 0);
  }
  if (zip_close(zip) != 0) {
    std::string msg = zip_strerror(zip);
    zip_discard(zip);
    fail({path.string()}, "cannot write archive: " + msg);
  }
  out.commit();
}

NpzArchive read_npz(const std::filesystem::path& path) {
  require_regular_file(path);
  int err = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!zip) fail({path.string()}, "not a readable .npz (zip) archive");
  NpzArchive out;
  std::error_code ec;
  const uint64_t file_bytes = std::filesystem::file_size(path, ec);
  zip_int64_t n = zip_get_num_entries(zip, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    if (zip_stat_index(zip, zip_uint64_t(i), 0, &st) != 0) continue;
    std::string name = st.name;
    // Declared sizes are checked against the file before anything is allocated:
    // a stored entry is no larger than the file, a deflated one at most 1032
    // times its compressed bytes (deflate's limit), and none over 8 GiB. The
    // compressed bytes are themselves declared: no more than the file holds.
    const bool stored = (st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method == ZIP_CM_STORE;
    const uint64_t compressed = std::min<uint64_t>(uint64_t(st.comp_size), file_bytes);
    const uint64_t bound = stored ? file_bytes : std::min<uint64_t>(compressed * 1032 + 1024, uint64_t(1) << 33);
    if (st.size > bound || st.size > (uint64_t(1) << 33)) {
      zip_discard(zip);
      fail({path.string(), 0, name}, "declares " + std::to_string(st.size) + " bytes, more than the archive can hold (" +
                                         std::to_string(file_bytes) + " bytes on disk); a damaged or hostile file");
    }
    // An .npy entry is inflated in steps: its magic and header first, so an
    // entry that is no array, or holds far more bytes than its header
    // describes (a bomb of zeros), fails before anything near its declared
    // size is allocated.
    const bool npy = name.size() > 4 && name.substr(name.size() - 4) == ".npy";
    const std::string context = path.string() + ":" + (npy ? name.substr(0, name.size() - 4) : name);
    std::vector<uint8_t> bytes;
    zip_file_t* f = zip_fopen_index(zip, zip_uint64_t(i), 0);
    bool ok = f != nullptr;
    auto read_to = [&](uint64_t upto) {
      const size_t have = bytes.size();
      if (!ok || upto <= have) return;
      bytes.resize(size_t(upto));
      ok = zip_fread(f, bytes.data() + have, upto - have) == zip_int64_t(upto - have);
    };
    try {
      if (npy) {
        read_to(std::min<uint64_t>(st.size, 12));
        if (ok && (bytes.size() < 10 || std::memcmp(bytes.data(), "\x93NUMPY", 6) != 0)) fail({context}, "not a .npy array (bad magic)");
        const uint64_t head = npy_header_bytes(bytes);
        if (ok && head > 0 && head <= st.size) {
          read_to(head);
          const NpyHeader h = parse_npy_header(bytes, size_t(st.size - head), context);
          // numpy reads what the header describes and ignores what follows;
          // so does strider, up to twice the array and 64 KiB.
          if (ok && !h.objects && st.size > 2 * (head + h.data_bytes) + (uint64_t(1) << 16))
            fail({context}, "holds " + std::to_string(st.size) + " bytes; its .npy header describes " +
                                std::to_string(head + h.data_bytes) + " (a damaged or hostile file)");
        }
      }
      read_to(st.size);
      if (f) zip_fclose(f);
      f = nullptr;
      if (!ok) fail({path.string(), 0, name}, "cannot read archive entry");
      if (npy) name.resize(name.size() - 4);
      out[name] = decode_npy(bytes, context);
    } catch (...) {
      if (f) zip_fclose(f);
      zip_discard(zip);
      throw;
    }
  }
  zip_discard(zip);
  return out;
}

}  // namespace strider
