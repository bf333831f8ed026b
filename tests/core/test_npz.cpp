#include <gtest/gtest.h>
#include <zip.h>

#include "core/error.h"
#include "core/files.h"
#include "core/npz.h"
#include "test_support.h"

using namespace strider;

TEST(Npz, RoundTripStoredAndCompressed) {
  test::ScratchDir dir;
  for (bool compress : {false, true}) {
    NpzArchive a;
    a["x"] = npy_float32({1.5f, -2.0f, 3.25f, 4.0f, 5.0f, 6.0f}, {2, 3});
    a["n"] = npy_int32({7, -8, 9}, {3});
    a["fps"] = npy_scalar(60.0);
    a["name"] = npy_string("16_15");
    auto path = dir / (compress ? "c.npz" : "s.npz");
    write_npz(path, a, compress);
    NpzArchive b = read_npz(path);
    ASSERT_EQ(b.size(), 4u);
    EXPECT_EQ(b["x"].shape, (std::vector<size_t>{2, 3}));
    EXPECT_EQ(b["x"].to_doubles("x"), (std::vector<double>{1.5, -2, 3.25, 4, 5, 6}));
    EXPECT_EQ(b["n"].to_doubles("n"), (std::vector<double>{7, -8, 9}));
    EXPECT_TRUE(b["fps"].shape.empty());
    EXPECT_EQ(b["fps"].to_doubles("fps")[0], 60.0);
    EXPECT_EQ(b["name"].to_string("name"), "16_15");
  }
}

TEST(Npz, HeaderIsNumpyCompatible) {
  // numpy requires the header to pad the data offset to a multiple of 64 and end in '\n'.
  std::string bytes = encode_npy(npy_float64({1, 2, 3}, {3}));
  ASSERT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  size_t header_len = size_t(uint8_t(bytes[8])) | (size_t(uint8_t(bytes[9])) << 8);
  EXPECT_EQ((10 + header_len) % 64, 0u);
  EXPECT_EQ(bytes[10 + header_len - 1], '\n');
  EXPECT_NE(bytes.find("'descr': '<f8'"), std::string::npos);
  EXPECT_NE(bytes.find("'shape': (3,)"), std::string::npos);
}

TEST(Npz, BadInputNamesTheFile) {
  test::ScratchDir dir;
  auto junk = dir.write("junk.npz", "this is not a zip archive");
  try {
    read_npz(junk);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.npz"), std::string::npos);
  }
  EXPECT_THROW(read_npz(dir / "missing.npz"), InputError);
  std::vector<uint8_t> truncated = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, 4, 0, '{', '}'};
  EXPECT_THROW(decode_npy(truncated, "t"), InputError);
}

TEST(Npz, FailedWriteLeavesNothingBehind) {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir / "out.npz");  // a folder where the file should go
  NpzArchive a;
  a["x"] = npy_scalar(1);
  EXPECT_THROW(write_npz(dir / "out.npz", a), InputError);
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 0) << "no temporary file may remain";
}

// A 1 KB archive whose directory claims a 4 GB entry is refused before the
// 4 GB are allocated (issue 13: memory from tiny files).
TEST(Npz, ADeclaredSizeTheFileCannotHoldIsRefused) {
  test::ScratchDir dir;
  NpzArchive a;
  a["x"] = npy_float32(std::vector<float>(16, 1.f), {16});
  write_npz(dir / "a.npz", a);
  std::string bytes = read_file(dir / "a.npz");
  const size_t central = bytes.find(std::string("PK\x01\x02", 4));
  ASSERT_NE(central, std::string::npos);
  for (int k = 0; k < 4; ++k) bytes[central + 24 + size_t(k)] = char(k == 3 ? 0xf0 : 0x00);  // uncompressed size 0xf0000000
  write_file_atomic(dir / "big.npz", bytes);
  try {
    read_npz(dir / "big.npz");
    FAIL() << "read a 4 GB entry from a " << bytes.size() << "-byte file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 4026531840 bytes"), std::string::npos) << e.what();
  }
}

// A header whose shape multiplies past 2^64 (or is negative) is a located
// error, not a wrapped-around size (issue 13).
TEST(Npz, ShapesThatOverflowOrGoNegativeAreRefused) {
  const std::string good = encode_npy(npy_float32(std::vector<float>(16, 1.f), {16}));
  auto with_shape = [&](const std::string& shape) {
    std::string b = good;
    const size_t at = b.find("(16,)");
    b.replace(at, 5, shape);
    const size_t nl = b.find('\n', at);
    b.erase(nl - (shape.size() - 5), shape.size() - 5);  // keep the header length: take the padding
    return std::vector<uint8_t>(b.begin(), b.end());
  };
  for (const std::string shape : {"(4294967296, 4294967296, 4)", "(-1, 16)"}) {
    try {
      decode_npy(with_shape(shape), "x.npy");
      FAIL() << shape << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("x.npy: shape: "), std::string::npos) << shape << ": " << e.what();
    }
  }
  EXPECT_EQ(decode_npy(with_shape("(4, 4)"), "x.npy").size(), 16u) << "the same bytes with a shape that fits still read";
}

namespace {
// An archive of one deflated entry holding `bytes` as they are (libzip
// directly: write_npz only writes well-formed arrays).
void write_raw_npz(const std::filesystem::path& path, const std::string& name, const std::string& bytes) {
  int err = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(zip, nullptr);
  zip_source_t* src = zip_source_buffer(zip, bytes.data(), bytes.size(), 0);
  ASSERT_GE(zip_file_add(zip, name.c_str(), src, ZIP_FL_OVERWRITE), 0);
  ASSERT_EQ(zip_close(zip), 0);
}

std::string npz_error(const std::filesystem::path& path) {
  return test::input_error_of([&] { read_npz(path); });
}
}  // namespace

// An entry that inflates to far more than its file (16 MB of zeros in a
// 16 KB archive) is read header first: it fails on its magic, naming the
// entry, before the entry's declared size is allocated. And a valid header
// followed by far more bytes than its shape describes is refused too.
TEST(Npz, AnEntryIsCheckedByItsHeaderBeforeItIsInflated) {
  test::ScratchDir dir;
  write_raw_npz(dir / "bomb.npz", "joints.npy", std::string(size_t(16) << 20, '\0'));
  EXPECT_LT(std::filesystem::file_size(dir / "bomb.npz"), size_t(1) << 20);
  std::string m = npz_error(dir / "bomb.npz");
  EXPECT_NE(m.find("bomb.npz:joints: not a .npy array (bad magic)"), std::string::npos) << m;

  const std::string array = encode_npy(npy_float32(std::vector<float>(16, 1.f), {16}));
  write_raw_npz(dir / "padded.npz", "x.npy", array + std::string(size_t(1) << 20, '\0'));
  m = npz_error(dir / "padded.npz");
  EXPECT_NE(m.find("padded.npz:x: holds " + std::to_string(array.size() + (size_t(1) << 20)) + " bytes; its .npy header describes " +
                   std::to_string(array.size())),
            std::string::npos)
      << m;
  write_raw_npz(dir / "exact.npz", "x.npy", array);
  EXPECT_EQ(read_npz(dir / "exact.npz").at("x").size(), 16u) << "an entry of exactly its header's size reads";
  write_raw_npz(dir / "trailing.npz", "x.npy", array + std::string(100, '\0'));
  EXPECT_EQ(read_npz(dir / "trailing.npz").at("x").size(), 16u) << "a few bytes past the array are ignored, as numpy does";
  write_raw_npz(dir / "short.npz", "x.npy", array.substr(0, array.size() - 4));
  EXPECT_NE(npz_error(dir / "short.npz").find("shape: declares more values than the file holds (60 bytes of data)"), std::string::npos)
      << npz_error(dir / "short.npz");
  write_raw_npz(dir / "tiny.npz", "x.npy", "\x93NUMPY");
  EXPECT_NE(npz_error(dir / "tiny.npz").find("tiny.npz:x: not a .npy array (bad magic)"), std::string::npos) << npz_error(dir / "tiny.npz");
}
