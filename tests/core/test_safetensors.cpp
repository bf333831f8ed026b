#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "core/files.h"
#include "core/safetensors.h"
#include "test_support.h"

using namespace strider;

TEST(Safetensors, RoundTripKeepsTensorsAndMetadata) {
  test::ScratchDir dir;
  SafeTensors st;
  st.tensors["a.weight"] = st_float32(std::vector<float>{1, 2, 3, 4, 5, 6}, {2, 3});
  st.tensors["b"] = st_float32(std::vector<float>{-1.5f}, {1});
  st.metadata["config"] = "{\"kind\":\"tae\"}";
  write_safetensors(dir / "m.safetensors", st);
  std::string raw = read_file(dir / "m.safetensors");
  uint64_t n = 0;
  for (int i = 0; i < 8; ++i) n |= uint64_t(uint8_t(raw[size_t(i)])) << (8 * i);
  EXPECT_EQ((8 + n) % 8, 0u) << "data section is 8-byte aligned";
  EXPECT_EQ(raw.size(), 8 + n + 7 * 4);
  SafeTensors back = read_safetensors(dir / "m.safetensors");
  EXPECT_EQ(back.metadata.at("config"), st.metadata.at("config"));
  EXPECT_EQ(back.floats("a.weight", "t", {2, 3}), (std::vector<float>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(back.floats("b", "t"), std::vector<float>{-1.5f});
}

TEST(Safetensors, BadFilesNameTheProblem) {
  test::ScratchDir dir;
  auto expect_error = [&](const std::string& bytes, const std::string& needle) {
    auto p = dir / "bad.safetensors";
    write_file_atomic(p, bytes);
    try {
      read_safetensors(p);
      ADD_FAILURE() << "accepted a bad file, expected: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.safetensors"), std::string::npos) << e.what();
    }
  };
  auto with_header = [](const std::string& json, size_t data) {
    std::string s(8, '\0');
    for (int i = 0; i < 8; ++i) s[size_t(i)] = char((json.size() >> (8 * i)) & 0xff);
    return s + json + std::string(data, '\0');
  };
  expect_error("abc", "shorter than");
  expect_error(with_header("{\"x\": ", 0), "invalid JSON");
  expect_error(with_header("{\"x\":{\"dtype\":\"F32\",\"shape\":[2],\"data_offsets\":[0,4]}}", 4), "does not match");
  expect_error(with_header("{\"x\":{\"dtype\":\"F32\",\"shape\":[1],\"data_offsets\":[0,8]}}", 4), "outside");
  expect_error(with_header("{\"x\":{\"dtype\":\"Q9\",\"shape\":[1],\"data_offsets\":[0,4]}}", 4), "unknown dtype");
  expect_error(with_header("{\"x\":{\"dtype\":\"F32\",\"shape\":[1],\"data_offsets\":[0,4]}}", 8), "tile");
  std::string big(8, '\xff');
  expect_error(big, "exceeds");
  SafeTensors ok;
  ok.tensors["w"] = st_float32(std::vector<float>{1, 2}, {2});
  EXPECT_THROW(ok.floats("w", "ctx", {3}), InputError);
  EXPECT_THROW(ok.floats("missing", "ctx"), InputError);
  // Damaged weights (NaN, infinity) are an error naming the file and tensor.
  for (float bad : {std::nanf(""), INFINITY}) {
    SafeTensors st;
    st.tensors["mlp.0.weight"] = st_float32(std::vector<float>{1, bad, 3}, {3});
    write_safetensors(dir / "nan.safetensors", st);
    SafeTensors back = read_safetensors(dir / "nan.safetensors");
    try {
      back.floats("mlp.0.weight", (dir / "nan.safetensors").string());
      ADD_FAILURE() << "accepted a non-finite weight";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("nan.safetensors: mlp.0.weight: value 1 of 3 is " + std::string(std::isnan(bad) ? "NaN" : "infinite")),
                std::string::npos)
          << msg;
    }
  }
}

// The header alone: the same metadata as the whole read, from a file whose
// tensors are cut off (so their bytes are not what it reads), and the same
// located errors for a broken header.
TEST(Safetensors, MetadataAloneReadsTheHeaderOnly) {
  test::ScratchDir dir;
  SafeTensors st;
  st.tensors["w"] = st_float32(std::vector<float>(1000, 0.5f), {1000});
  st.metadata["info"] = "{\"data\":\"/d\"}";
  st.metadata["config"] = "{}";
  write_safetensors(dir / "m.safetensors", st);
  EXPECT_EQ(read_safetensors_metadata(dir / "m.safetensors"), read_safetensors(dir / "m.safetensors").metadata);
  std::string raw = read_file(dir / "m.safetensors");
  write_file_atomic(dir / "cut.safetensors", raw.substr(0, raw.size() - 2000));
  EXPECT_THROW(read_safetensors(dir / "cut.safetensors"), InputError);
  EXPECT_EQ(read_safetensors_metadata(dir / "cut.safetensors"), st.metadata);
  for (const auto& [bytes, needle] : std::vector<std::pair<std::string, std::string>>{
           {"abc", "shorter than"},
           {std::string(8, '\xff'), "exceeds"},
           {std::string("\x06\0\0\0\0\0\0\0{\"x\": ", 14), "invalid JSON"},
           {std::string("\x18\0\0\0\0\0\0\0{\"__metadata__\":{\"a\":3}}", 32), "__metadata__.a: expected a string"}}) {
    write_file_atomic(dir / "bad.safetensors", bytes);
    const std::string message = test::input_error_of([&] { read_safetensors_metadata(dir / "bad.safetensors"); });
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_NE(message.find("bad.safetensors"), std::string::npos) << message;
  }
}
