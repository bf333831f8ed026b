// core/pickle.h: numpy's own pickle of MDM's results dict reads back as the
// data it holds, and a pickle that would run code, or is malformed, is an
// input error naming the byte -- never a crash, a leak or a call.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/npz.h"
#include "core/pickle.h"

using namespace strider;

namespace {
const std::filesystem::path kExamples = std::filesystem::path(STRIDER_SOURCE_DIR) / "scenes" / "examples";

NpyArray npy_file(const std::filesystem::path& path) {
  const std::string b = read_file(path);
  return decode_npy(std::vector<uint8_t>(b.begin(), b.end()), path.string());
}

std::string pickle_error_of(const std::string& pickle) {
  try {
    read_pickle(std::vector<uint8_t>(pickle.begin(), pickle.end()), "p.pkl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// scenes/examples/mdm_results.npy was written by numpy (tools/make_mdm_example.py)
// from tae_16_15_smpl22.npy, which numpy also wrote without pickling.
TEST(Pickle, NumpysPickleOfMdmResultsHoldsTheArraysAndTexts) {
  const NpyArray objects = npy_file(kExamples / "mdm_results.npy");
  ASSERT_EQ(objects.dtype, "|O");
  const Pickle p = read_pickle(objects.bytes, "mdm_results.npy");
  ASSERT_EQ(p.root->kind, PyValue::Kind::Array);
  ASSERT_EQ(p.root->items.size(), 1u);  // a 0-d object array holding the dict
  const PyValue& dict = *p.root->items[0];
  const PyRef motion = dict.get("motion"), text = dict.get("text"), lengths = dict.get("lengths");
  ASSERT_TRUE(motion && text && lengths);
  EXPECT_EQ(motion->array.dtype, "<f4");
  EXPECT_EQ(motion->array.shape, (std::vector<size_t>{2, 22, 3, 79}));
  ASSERT_EQ(text->kind, PyValue::Kind::List);
  ASSERT_EQ(text->items.size(), 2u);
  EXPECT_EQ(text->items[1]->text, "the same walk, two seconds shorter");
  EXPECT_EQ(lengths->array.to_doubles("lengths"), (std::vector<double>{79, 39}));
  EXPECT_EQ(dict.get("num_samples")->integer, 2);
  EXPECT_EQ(dict.get("nothing"), nullptr);
  // Sample 0 is the plain array, transposed from (T, J, 3) to (J, 3, T).
  const NpyArray plain = npy_file(kExamples / "tae_16_15_smpl22.npy");
  const std::vector<double> a = motion->array.to_doubles("motion"), b = plain.to_doubles("plain");
  for (size_t t = 0; t < 79; t += 13)
    for (size_t j = 0; j < 22; j += 5)
      for (size_t k = 0; k < 3; ++k) EXPECT_EQ(a[(j * 3 + k) * 79 + t], b[(t * 22 + j) * 3 + k]) << t << " " << j << " " << k;
}

TEST(Pickle, AnythingThatWouldRunCodeIsRefused) {
  // os.system as protocol 0 writes it (the REDUCE that would call it never comes), and eval as protocol 4 does.
  EXPECT_EQ(pickle_error_of("cos\nsystem\n(S'echo hi'\ntR."),
            "p.pkl: pickle byte 0: refers to 'os system': only numpy's array reconstructors are read, nothing that could run code");
  EXPECT_EQ(pickle_error_of("cos\nsystem\n."), "p.pkl: pickle byte 0: refers to 'os system': only numpy's array reconstructors are read, nothing that could run code");
  EXPECT_NE(pickle_error_of(std::string("\x80\x04\x8c\x08" "builtins" "\x8c\x04" "eval" "\x93.", 20)).find("refers to 'builtins eval'"), std::string::npos);
  // INST and OBJ build arbitrary classes: not opcodes a data pickle needs.
  EXPECT_NE(pickle_error_of("(i__main__\nEvil\n.").find("opcode 0x69"), std::string::npos);
  EXPECT_NE(pickle_error_of(std::string("\x80\x02(o.", 5)).find("opcode 0x6f"), std::string::npos);
}

TEST(Pickle, MalformedPicklesAreLocatedErrors) {
  EXPECT_EQ(pickle_error_of(""), "p.pkl: pickle byte 0: the pickle ends before its STOP");
  EXPECT_EQ(pickle_error_of(std::string("\x80\x03X\xff\xff\x00\x00" "ab", 9)), "p.pkl: pickle byte 7: the pickle ends inside a value of 65535 bytes");
  EXPECT_EQ(pickle_error_of("h\x05."), "p.pkl: pickle byte 0: refers to memo entry 5, which was never stored");
  EXPECT_EQ(pickle_error_of("."), "p.pkl: pickle byte 0: the stack is empty");
  EXPECT_EQ(pickle_error_of("Na."), "p.pkl: pickle byte 1: the stack is empty");
  EXPECT_EQ(pickle_error_of("(."), "p.pkl: pickle byte 1: a MARK where a value was expected");
  EXPECT_NE(pickle_error_of("N]e.").find("no MARK to pop to"), std::string::npos);
}

TEST(Pickle, CyclesAndDeepNestingCostNothingToFree) {
  // A list that holds itself: ] q0 h0 a .
  const Pickle cycle = read_pickle({']', 'q', 0, 'h', 0, 'a', '.'}, "cycle.pkl");
  ASSERT_EQ(cycle.root->items.size(), 1u);
  EXPECT_EQ(cycle.root->items[0], cycle.root);
  // 200,000 lists, each inside the one before (] q1 a 0 h1: a new list,
  // memoized, appended to the previous, which is popped for the new one);
  // freeing them must not recurse.
  std::vector<uint8_t> deep = {']', 'q', 0};
  for (int i = 0; i < 200000; ++i) deep.insert(deep.end(), {']', 'q', 1, 'a', '0', 'h', 1});
  deep.insert(deep.end(), {'0', 'h', 0, '.'});
  const Pickle p = read_pickle(deep, "deep.pkl");
  EXPECT_EQ(p.values.size(), 200001u);
  EXPECT_EQ(p.root->items.size(), 1u);
}

// Python's own pickles of plain data (tests/fuzz/seeds/pickle/, pickle.dumps
// with protocols 3 to 5: frames, memoize, short strings, LONG1, floats).
TEST(Pickle, PythonsProtocolsThreeToFiveReadTheSameData) {
  for (int protocol : {3, 4, 5}) {
    const std::string b = read_file(std::filesystem::path(STRIDER_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "pickle" /
                                    ("data_protocol" + std::to_string(protocol) + ".pkl"));
    const Pickle p = read_pickle(std::vector<uint8_t>(b.begin(), b.end()), "data.pkl");
    const PyValue& d = *p.root;
    ASSERT_EQ(d.kind, PyValue::Kind::Dict) << protocol;
    EXPECT_EQ(d.get("text")->items.at(1)->text, "a person runs") << protocol;
    EXPECT_EQ(d.get("lengths")->items.at(0)->integer, 79) << protocol;
    EXPECT_EQ(d.get("fps")->real, 20.0) << protocol;
    EXPECT_EQ(d.get("ok")->kind, PyValue::Kind::Bool) << protocol;
    EXPECT_EQ(d.get("none")->kind, PyValue::Kind::None) << protocol;
    EXPECT_EQ(d.get("pair")->items.at(1)->text, std::string("\x00\x01", 2)) << protocol;
    EXPECT_EQ(d.get("big")->integer, int64_t(1) << 40) << protocol;
  }
  // Protocol 2 writes bytes through _codecs.encode: a global, refused like any other.
  const std::string b2 = read_file(std::filesystem::path(STRIDER_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "pickle" / "data_protocol2.pkl");
  EXPECT_NE(pickle_error_of(b2).find("refers to '_codecs encode'"), std::string::npos) << pickle_error_of(b2);
}
