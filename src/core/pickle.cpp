#include "core/pickle.h"

#include <cctype>
#include <cstring>
#include <map>

#include "core/error.h"

namespace strider {
namespace {

// numpy's reconstructors, under numpy 1 and numpy 2 module names.
bool is_global(const PyValue& v, const char* name) {
  if (v.kind != PyValue::Kind::Global) return false;
  const std::string n = name;
  return v.text == "numpy.core.multiarray " + n || v.text == "numpy._core.multiarray " + n || v.text == "numpy " + n;
}

size_t itemsize_of(const std::string& descr) {  // "<f4" -> 4 ("U": 4 bytes a character)
  size_t n = 0;
  for (size_t i = 2; i < descr.size() && std::isdigit(static_cast<unsigned char>(descr[i])); ++i) n = n * 10 + size_t(descr[i] - '0');
  return descr.size() > 1 && descr[1] == 'U' ? 4 * n : n;
}

class Machine {
 public:
  Machine(const std::vector<uint8_t>& b, const std::string& context, Pickle& out) : b_(b), context_(context), out_(out) {}

  PyRef run() {
    while (true) {
      const size_t at = pos_;
      const uint8_t op = byte();
      switch (op) {
        case 0x80: byte(); break;                              // PROTO
        case 0x95: take(8); break;                             // FRAME (a length hint)
        case '.': return pop(at);                              // STOP
        case '(': push(make(PyValue::Kind::Mark)); break;      // MARK
        case 'N': push(make(PyValue::Kind::None)); break;      // NONE
        case 0x88: case 0x89: push(boolean(op == 0x88)); break;  // NEWTRUE, NEWFALSE
        case 'K': push(integer(byte())); break;                // BININT1
        case 'M': push(integer(int64_t(le(2)))); break;        // BININT2
        case 'J': push(integer(int32_t(uint32_t(le(4))))); break;  // BININT
        case 0x8a: push(long1(at)); break;                     // LONG1
        case 'G': push(real()); break;                         // BINFLOAT
        case 'X': push(str(le(4), PyValue::Kind::Str)); break;  // BINUNICODE
        case 0x8c: push(str(byte(), PyValue::Kind::Str)); break;  // SHORT_BINUNICODE
        case 0x8d: push(str(le(8), PyValue::Kind::Str)); break;  // BINUNICODE8
        case 'C': push(str(byte(), PyValue::Kind::Bytes)); break;  // SHORT_BINBYTES
        case 'B': push(str(le(4), PyValue::Kind::Bytes)); break;  // BINBYTES
        case 0x8e: push(str(le(8), PyValue::Kind::Bytes)); break;  // BINBYTES8
        case 'c': push(global_from_text(at)); break;           // GLOBAL
        case 0x93: push(stack_global(at)); break;              // STACK_GLOBAL
        case ')': push(make(PyValue::Kind::Tuple)); break;     // EMPTY_TUPLE
        case 0x85: case 0x86: case 0x87: push(tuple_of(size_t(op - 0x84), at)); break;  // TUPLE1..3
        case 't': push(tuple_from_mark(at)); break;            // TUPLE
        case ']': push(make(PyValue::Kind::List)); break;      // EMPTY_LIST
        case '}': push(make(PyValue::Kind::Dict)); break;      // EMPTY_DICT
        case 'a': append(at); break;                           // APPEND
        case 'e': append_mark(at); break;                      // APPENDS
        case 's': set_item(at); break;                       // SETITEM
        case 'u': set_items_mark(at); break;                   // SETITEMS
        case 'q': memo_[byte()] = top(at); break;              // BINPUT
        case 'r': memo_[le(4)] = top(at); break;               // LONG_BINPUT
        case 0x94: memo_[memo_.size()] = top(at); break;       // MEMOIZE
        case 'h': push(memo(byte(), at)); break;               // BINGET
        case 'j': push(memo(le(4), at)); break;                // LONG_BINGET
        case 'R': reduce(at); break;                           // REDUCE
        case 'b': build(at); break;                            // BUILD
        case '0': pop(at); break;                              // POP
        default:
          fail(at, "opcode 0x" + hex(op) + " is not one a data pickle uses (strider reads data, it runs no code)");
      }
    }
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& message) const {
    strider::fail(Where{context_, 0, "pickle byte " + std::to_string(at)}, message);
  }
  static std::string hex(uint8_t v) {
    const char* d = "0123456789abcdef";
    return {d[v >> 4], d[v & 15]};
  }
  uint8_t byte() {
    if (pos_ >= b_.size()) fail(pos_, "the pickle ends before its STOP");
    return b_[pos_++];
  }
  const uint8_t* take(uint64_t n) {
    if (n > b_.size() - pos_) fail(pos_, "the pickle ends inside a value of " + std::to_string(n) + " bytes");
    const uint8_t* p = b_.data() + pos_;
    pos_ += size_t(n);
    return p;
  }
  uint64_t le(int n) {
    const uint8_t* p = take(uint64_t(n));
    uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = v << 8 | p[i];
    return v;
  }
  void push(PyRef v) { stack_.push_back(std::move(v)); }
  PyRef top(size_t at) const {
    if (stack_.empty()) fail(at, "the stack is empty");
    return stack_.back();
  }
  PyRef pop(size_t at) {
    PyRef v = top(at);
    stack_.pop_back();
    if (v->kind == PyValue::Kind::Mark) fail(at, "a MARK where a value was expected");
    return v;
  }
  std::vector<PyRef> pop_to_mark(size_t at) {
    size_t k = stack_.size();
    while (k > 0 && stack_[k - 1]->kind != PyValue::Kind::Mark) --k;
    if (k == 0) fail(at, "no MARK to pop to");
    std::vector<PyRef> out(stack_.begin() + long(k), stack_.end());
    stack_.resize(k - 1);
    return out;
  }
  PyRef memo(uint64_t key, size_t at) const {
    auto it = memo_.find(key);
    if (it == memo_.end()) fail(at, "refers to memo entry " + std::to_string(key) + ", which was never stored");
    return it->second;
  }
  PyRef make(PyValue::Kind kind) {
    out_.values.push_back(std::make_unique<PyValue>());
    out_.values.back()->kind = kind;
    return out_.values.back().get();
  }
  PyRef boolean(bool v) {
    PyRef r = make(PyValue::Kind::Bool);
    r->integer = v;
    return r;
  }
  PyRef integer(int64_t v) {
    PyRef r = make(PyValue::Kind::Int);
    r->integer = v;
    return r;
  }
  PyRef long1(size_t at) {
    const uint8_t n = byte();
    if (n > 8) fail(at, "an integer of " + std::to_string(n) + " bytes (at most 8)");
    const uint8_t* p = take(n);
    uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = v << 8 | p[i];
    if (n > 0 && n < 8 && (p[n - 1] & 0x80)) v |= ~uint64_t(0) << (8 * n);  // sign-extend
    return integer(int64_t(v));
  }
  PyRef real() {
    const uint8_t* p = take(8);  // big-endian IEEE 754
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | p[i];
    PyRef r = make(PyValue::Kind::Float);
    std::memcpy(&r->real, &bits, 8);
    return r;
  }
  PyRef str(uint64_t n, PyValue::Kind kind) {
    const uint8_t* p = take(n);
    PyRef r = make(kind);
    r->text.assign(reinterpret_cast<const char*>(p), size_t(n));
    return r;
  }
  PyRef global(std::string name, size_t at) {
    PyRef g = make(PyValue::Kind::Global);
    g->text = std::move(name);
    for (const char* ok : {"_reconstruct", "ndarray", "dtype", "scalar"})
      if (is_global(*g, ok)) return g;
    fail(at, "refers to '" + g->text + "': only numpy's array reconstructors are read, nothing that could run code");
  }
  PyRef global_from_text(size_t at) {
    auto line = [&] {
      std::string s;
      for (uint8_t c; (c = byte()) != '\n';) s += char(c);
      return s;
    };
    std::string module = line(), name = line();
    return global(module + " " + name, at);
  }
  PyRef stack_global(size_t at) {
    PyRef name = pop(at), module = pop(at);
    if (name->kind != PyValue::Kind::Str || module->kind != PyValue::Kind::Str) fail(at, "STACK_GLOBAL needs two strings");
    return global(module->text + " " + name->text, at);
  }
  PyRef tuple_of(size_t n, size_t at) {
    PyRef t = make(PyValue::Kind::Tuple);
    t->items.resize(n);
    for (size_t i = n; i-- > 0;) t->items[i] = pop(at);
    return t;
  }
  PyRef tuple_from_mark(size_t at) {
    PyRef t = make(PyValue::Kind::Tuple);
    t->items = pop_to_mark(at);
    return t;
  }
  PyRef container(PyValue::Kind kind, size_t at) {
    PyRef c = top(at);
    if (c->kind != kind) fail(at, kind == PyValue::Kind::List ? "APPEND onto something that is not a list" : "SETITEM onto something that is not a dict");
    return c;
  }
  void append(size_t at) {
    PyRef v = pop(at);
    container(PyValue::Kind::List, at)->items.push_back(v);
  }
  void append_mark(size_t at) {
    std::vector<PyRef> values = pop_to_mark(at);
    PyRef list = container(PyValue::Kind::List, at);
    list->items.insert(list->items.end(), values.begin(), values.end());
  }
  void set_item(size_t at) {
    PyRef value = pop(at), key = pop(at);
    PyRef dict = container(PyValue::Kind::Dict, at);
    dict->items.push_back(key);
    dict->items.push_back(value);
  }
  void set_items_mark(size_t at) {
    std::vector<PyRef> kv = pop_to_mark(at);
    if (kv.size() % 2) fail(at, "SETITEMS with a key and no value");
    PyRef dict = container(PyValue::Kind::Dict, at);
    dict->items.insert(dict->items.end(), kv.begin(), kv.end());
  }

  // REDUCE: callable(*args) for the three numpy reconstructors only.
  void reduce(size_t at) {
    PyRef args = pop(at), callable = pop(at);
    if (args->kind != PyValue::Kind::Tuple) fail(at, "REDUCE without an argument tuple");
    if (is_global(*callable, "_reconstruct")) {
      push(make(PyValue::Kind::Array));  // its shape, dtype and data come with BUILD
    } else if (is_global(*callable, "dtype")) {
      if (args->items.empty() || args->items[0]->kind != PyValue::Kind::Str) fail(at, "dtype() without its name");
      PyRef d = make(PyValue::Kind::DType);
      d->text = "|" + args->items[0]->text;  // the byte order comes with BUILD
      push(d);
    } else if (is_global(*callable, "scalar")) {  // numpy.float32(1.5) and the like: (dtype, bytes)
      if (args->items.size() != 2 || args->items[0]->kind != PyValue::Kind::DType || args->items[1]->kind != PyValue::Kind::Bytes)
        fail(at, "scalar() expects a dtype and its bytes");
      NpyArray a;
      a.dtype = args->items[0]->text;
      a.bytes.assign(args->items[1]->text.begin(), args->items[1]->text.end());
      if (a.bytes.size() != itemsize_of(a.dtype)) fail(at, "scalar of dtype " + a.dtype + " with " + std::to_string(a.bytes.size()) + " bytes");
      const double v = a.to_doubles(context_).at(0);
      PyRef r = make(PyValue::Kind::Float);
      r->real = v;
      push(r);
    } else {
      fail(at, "REDUCE calls '" + callable->text + "': only numpy's reconstructors are read");
    }
  }

  // BUILD: the state of a dtype (byte order) or of an array (shape, dtype, data).
  void build(size_t at) {
    PyRef state = pop(at), object = top(at);
    if (state->kind != PyValue::Kind::Tuple) fail(at, "BUILD with a state that is not a tuple");
    const auto& s = state->items;
    if (object->kind == PyValue::Kind::DType) {
      if (s.size() < 2 || s[1]->kind != PyValue::Kind::Str || s[1]->text.size() != 1) fail(at, "a dtype's state lacks its byte order");
      object->text[0] = s[1]->text[0] == '=' ? '<' : s[1]->text[0];
      return;
    }
    if (object->kind != PyValue::Kind::Array) fail(at, "BUILD on something that is not a numpy array or dtype");
    if (s.size() != 5 || s[1]->kind != PyValue::Kind::Tuple || s[2]->kind != PyValue::Kind::DType)
      fail(at, "an array's state is not (version, shape, dtype, fortran, data)");
    if (s[3]->kind != PyValue::Kind::Bool || s[3]->integer) fail(at, "Fortran-order arrays are not supported; save with np.ascontiguousarray");
    NpyArray& a = object->array;
    a.dtype = s[2]->text;
    size_t count = 1;
    for (const PyRef& d : s[1]->items) {
      if (d->kind != PyValue::Kind::Int || d->integer < 0) fail(at, "an array dimension that is not a non-negative integer");
      if (d->integer > 0 && count > (size_t(1) << 40) / size_t(d->integer)) fail(at, "an array of more than 2^40 elements");
      count *= size_t(d->integer);
      a.shape.push_back(size_t(d->integer));
    }
    if (a.dtype.size() > 1 && a.dtype[1] == 'O') {  // objects: a list of them
      if (s[4]->kind != PyValue::Kind::List || s[4]->items.size() != count) fail(at, "an object array whose items do not match its shape");
      object->items = s[4]->items;
      return;
    }
    const size_t itemsize = itemsize_of(a.dtype);
    if (itemsize == 0) fail(at, "an array of dtype '" + a.dtype + "', which strider does not read");
    if (s[4]->kind != PyValue::Kind::Bytes || s[4]->text.size() != count * itemsize)
      fail(at, "an array of " + std::to_string(count) + " x " + std::to_string(itemsize) + " bytes whose data does not match");
    a.bytes.assign(s[4]->text.begin(), s[4]->text.end());
  }

  const std::vector<uint8_t>& b_;
  const std::string context_;
  size_t pos_ = 0;
  Pickle& out_;
  std::vector<PyRef> stack_;
  std::map<uint64_t, PyRef> memo_;
};

}  // namespace

PyRef PyValue::get(const std::string& key) const {
  if (kind != Kind::Dict) return nullptr;
  for (size_t i = 0; i + 1 < items.size(); i += 2)
    if (items[i]->kind == Kind::Str && items[i]->text == key) return items[i + 1];
  return nullptr;
}

Pickle read_pickle(const std::vector<uint8_t>& bytes, const std::string& context) {
  Pickle out;
  out.root = Machine(bytes, context, out).run();
  return out;
}

}  // namespace strider
