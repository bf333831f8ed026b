// A restricted reader of Python pickles, for the object arrays numpy.save
// writes with allow_pickle (MDM's results.npy: a dict of 'motion', 'text',
// 'lengths'). It reads data only: None, booleans, integers, floats, strings,
// bytes, lists, tuples, dicts and numpy arrays. It never runs code: the only
// globals it accepts are numpy's array, dtype and scalar reconstructors,
// which it interprets itself; any other global or opcode is an input error
// naming the file, the byte offset and what it found.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/npz.h"

namespace strider {

struct PyValue;
using PyRef = PyValue*;  // owned by the Pickle: a memo may refer to one object twice, or make a cycle

struct PyValue {
  enum class Kind { None, Bool, Int, Float, Str, Bytes, List, Tuple, Dict, Array, DType, Global, Mark };
  Kind kind = Kind::None;
  int64_t integer = 0;          // Bool (0/1), Int
  double real = 0;              // Float
  std::string text;             // Str, Bytes, DType (numpy's descr, e.g. "<f4"), Global ("module name")
  std::vector<PyRef> items;     // List, Tuple; Dict as key, value, key, value ...; Array of objects ('O')
  NpyArray array;               // Array of numbers (dtype '|O' when its elements are `items`)

  // The value under a string key of a Dict, or null.
  PyRef get(const std::string& key) const;
};

// Every value of one pickle, owned flat, so cycles and deep nesting cost
// nothing to free; `root` is what the pickle's STOP returned.
struct Pickle {
  std::vector<std::unique_ptr<PyValue>> values;
  PyRef root = nullptr;
};

// Unpickles protocols 2 to 5. `context` names the file in errors.
Pickle read_pickle(const std::vector<uint8_t>& bytes, const std::string& context);

}  // namespace strider
