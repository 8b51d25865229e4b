#include "vsss/bt/script.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "vsss/bt/error.h"

namespace vsss::bt {

namespace {

enum class Tok : std::uint8_t {
  End,
  Number,
  String,
  Name,
  True,
  False,
  Assign,     // :=
  Set,        // =
  AddSet,     // +=
  SubSet,     // -=
  MulSet,     // *=
  DivSet,     // /=
  Eq,         // ==
  Ne,         // !=
  Lt,         // <
  Gt,         // >
  Le,         // <=
  Ge,         // >=
  And,        // &&
  Or,         // ||
  Not,        // !
  Plus,       // +
  Minus,      // -
  Star,       // *
  Slash,      // /
  LParen,     // (
  RParen,     // )
  Question,   // ?
  Colon,      // :
  Semicolon,  // ;
};

struct Token {
  Tok kind = Tok::End;
  std::string_view text;
  std::size_t column = 0;  // 1-based
};

enum class Op : std::uint8_t { Literal, Var, Not, Neg, And, Or, Arith, Compare, Ternary, Assign };

struct Node {
  Op op = Op::Literal;
  Tok tok = Tok::End;  // the operator of Arith/Assign
  int a = -1, b = -1, c = -1;
  Value literal;
  Entry* entry = nullptr;
  std::vector<int> operands;  // Compare: a chain "x < y <= z"
  std::vector<Tok> comparisons;
};

// A value during evaluation: strings are views into literals or blackboard entries, so that
// conditions evaluate without allocating.
struct SVal {
  Type type = Type::Any;
  bool b = false;
  std::int64_t i = 0;
  double d = 0.0;
  std::string_view s;
  const EnumInfo* e = nullptr;
};

SVal view(const Value& v) {
  SVal out;
  out.type = typeOf(v);
  switch (out.type) {
    case Type::Bool:
      out.b = std::get<bool>(v);
      break;
    case Type::Int:
      out.i = std::get<std::int64_t>(v);
      break;
    case Type::Double:
      out.d = std::get<double>(v);
      break;
    case Type::String:
      out.s = std::get<std::string>(v);
      break;
    case Type::Enum:
      out.i = std::get<EnumValue>(v).value;
      out.e = std::get<EnumValue>(v).info;
      break;
    case Type::Any:
      break;
  }
  return out;
}

Value materialize(const SVal& v) {
  switch (v.type) {
    case Type::Bool:
      return Value(v.b);
    case Type::Int:
      return Value(v.i);
    case Type::Double:
      return Value(v.d);
    case Type::String:
      return Value(std::string(v.s));
    case Type::Enum:
      return Value(EnumValue{v.e, v.i});
    case Type::Any:
      break;
  }
  return Value();
}

std::string show(const SVal& v) {
  const std::string text = toString(materialize(v));
  return v.type == Type::String ? "'" + text + "'" : text;
}

[[noreturn]] void runtimeError(const std::string& code, const std::string& what) {
  throw TreeError("script '" + code + "': " + what);
}

bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '@';
}
bool isNameChar(char c) {
  return isNameStart(c) || (c >= '0' && c <= '9');
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

class Lexer {
 public:
  explicit Lexer(std::string_view code) : code_(code) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      while (pos_ < code_.size() && (code_[pos_] == ' ' || code_[pos_] == '\t' ||
                                     code_[pos_] == '\n' || code_[pos_] == '\r')) {
        ++pos_;
      }
      if (pos_ >= code_.size()) break;
      out.push_back(next());
    }
    out.push_back({Tok::End, {}, code_.size() + 1});
    return out;
  }

 private:
  Token next() {
    const std::size_t start = pos_;
    const char c = code_[pos_];
    auto make = [&](Tok kind, std::size_t length) {
      pos_ = start + length;
      return Token{kind, code_.substr(start, length), start + 1};
    };
    auto at = [&](std::size_t k) { return start + k < code_.size() ? code_[start + k] : '\0'; };
    if (isDigit(c) || (c == '.' && isDigit(at(1)))) {
      std::size_t n = 1;
      while (isNameChar(at(n)) || at(n) == '.' ||
             ((at(n) == '+' || at(n) == '-') && (at(n - 1) == 'e' || at(n - 1) == 'E') &&
              !(at(1) == 'x' || at(1) == 'X'))) {
        ++n;
      }
      return make(Tok::Number, n);
    }
    if (isNameStart(c)) {
      std::size_t n = 1;
      while (isNameChar(at(n)) && at(n) != '@') ++n;
      const std::string_view word = code_.substr(start, n);
      if (word == "true") return make(Tok::True, n);
      if (word == "false") return make(Tok::False, n);
      return make(Tok::Name, n);
    }
    if (c == '\'' || c == '"') {
      const std::size_t close = code_.find(c, start + 1);
      if (close == std::string_view::npos) throw error(start + 1, "unterminated string");
      pos_ = close + 1;
      return Token{Tok::String, code_.substr(start + 1, close - start - 1), start + 1};
    }
    const char d = at(1);
    switch (c) {
      case ':':
        return d == '=' ? make(Tok::Assign, 2) : make(Tok::Colon, 1);
      case '=':
        return d == '=' ? make(Tok::Eq, 2) : make(Tok::Set, 1);
      case '+':
        return d == '=' ? make(Tok::AddSet, 2) : make(Tok::Plus, 1);
      case '-':
        return d == '=' ? make(Tok::SubSet, 2) : make(Tok::Minus, 1);
      case '*':
        return d == '=' ? make(Tok::MulSet, 2) : make(Tok::Star, 1);
      case '/':
        return d == '=' ? make(Tok::DivSet, 2) : make(Tok::Slash, 1);
      case '!':
        return d == '=' ? make(Tok::Ne, 2) : make(Tok::Not, 1);
      case '<':
        return d == '=' ? make(Tok::Le, 2) : make(Tok::Lt, 1);
      case '>':
        return d == '=' ? make(Tok::Ge, 2) : make(Tok::Gt, 1);
      case '&':
        if (d == '&') return make(Tok::And, 2);
        break;
      case '|':
        if (d == '|') return make(Tok::Or, 2);
        break;
      case '(':
        return make(Tok::LParen, 1);
      case ')':
        return make(Tok::RParen, 1);
      case '?':
        return make(Tok::Question, 1);
      case ';':
        return make(Tok::Semicolon, 1);
      default:
        break;
    }
    throw error(start + 1, "unexpected character '" + std::string(1, c) + "'");
  }

  TreeError error(std::size_t column, const std::string& what) const {
    return TreeError("cannot parse script '" + std::string(code_) + "': column " +
                     std::to_string(column) + ": " + what);
  }

  std::string_view code_;
  std::size_t pos_ = 0;
};

bool isAssignment(Tok t) {
  return t == Tok::Assign || t == Tok::Set || t == Tok::AddSet || t == Tok::SubSet ||
         t == Tok::MulSet || t == Tok::DivSet;
}
bool isComparison(Tok t) {
  return t == Tok::Eq || t == Tok::Ne || t == Tok::Lt || t == Tok::Gt || t == Tok::Le ||
         t == Tok::Ge;
}

}  // namespace

struct Script::Program {
  std::string code;
  std::vector<Node> nodes;
  std::vector<int> statements;

  SVal eval(int index) const;
  SVal arith(Tok op, const SVal& x, const SVal& y) const;
  bool compare(Tok op, const SVal& x, const SVal& y) const;
  bool truthy(const SVal& v) const;
};

namespace {

class Parser {
 public:
  Parser(std::string_view code, std::vector<Token> tokens, Blackboard& blackboard,
         std::vector<Node>& nodes)
      : code_(code), tokens_(std::move(tokens)), bb_(blackboard), nodes_(nodes) {}

  std::vector<int> program() {
    std::vector<int> statements;
    while (peek().kind != Tok::End) {
      if (peek().kind == Tok::Semicolon) {
        ++pos_;
        continue;
      }
      statements.push_back(statement());
      if (peek().kind != Tok::End && peek().kind != Tok::Semicolon) {
        throw error(peek(), "expected ';' or the end of the script");
      }
    }
    if (statements.empty()) throw error(peek(), "empty script");
    return statements;
  }

 private:
  // Parentheses and unary operators nest at most this deep.
  static constexpr int kMaxNesting = 64;
  static constexpr std::size_t kMaxNodes = 1024;

  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& take() { return tokens_[pos_++]; }

  TreeError error(const Token& at, const std::string& what) const {
    return TreeError("cannot parse script '" + std::string(code_) + "': column " +
                     std::to_string(at.column) + ": " + what);
  }

  int add(Node n) {
    // Evaluation recurses along the tree: a bounded size bounds the stack.
    if (nodes_.size() >= kMaxNodes) throw error(peek(), "script too long");
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  int statement() {
    if (peek().kind == Tok::Name && isAssignment(peek(1).kind)) {
      const Token& target = take();
      const Tok op = take().kind;
      if (target.text.size() == 1 && target.text[0] == '@') throw error(target, "missing name");
      if (bb_.enums().member(target.text)) {
        throw error(target, "cannot assign to enum value '" + std::string(target.text) + "'");
      }
      Node n;
      n.op = Op::Assign;
      n.tok = op;
      n.entry = &bb_.entry(target.text);
      n.a = expression(0);
      return add(std::move(n));
    }
    return expression(0);
  }

  int expression(int depth) {
    if (depth > kMaxNesting) throw error(peek(), "expression nested too deeply");
    const int condition = logicalOr(depth);
    if (peek().kind != Tok::Question) return condition;
    take();
    Node n;
    n.op = Op::Ternary;
    n.a = condition;
    n.b = expression(depth + 1);
    if (peek().kind != Tok::Colon) throw error(peek(), "expected ':' of '? :'");
    take();
    n.c = expression(depth + 1);
    return add(std::move(n));
  }

  int logicalOr(int depth) {
    int left = logicalAnd(depth);
    while (peek().kind == Tok::Or) {
      take();
      Node n;
      n.op = Op::Or;
      n.a = left;
      n.b = logicalAnd(depth);
      left = add(std::move(n));
    }
    return left;
  }

  int logicalAnd(int depth) {
    int left = comparison(depth);
    while (peek().kind == Tok::And) {
      take();
      Node n;
      n.op = Op::And;
      n.a = left;
      n.b = comparison(depth);
      left = add(std::move(n));
    }
    return left;
  }

  int comparison(int depth) {
    const int first = sum(depth);
    if (!isComparison(peek().kind)) return first;
    Node n;
    n.op = Op::Compare;
    n.operands.push_back(first);
    while (isComparison(peek().kind)) {
      n.comparisons.push_back(take().kind);
      n.operands.push_back(sum(depth));
    }
    return add(std::move(n));
  }

  int sum(int depth) {
    int left = product(depth);
    while (peek().kind == Tok::Plus || peek().kind == Tok::Minus) {
      Node n;
      n.op = Op::Arith;
      n.tok = take().kind;
      n.a = left;
      n.b = product(depth);
      left = add(std::move(n));
    }
    return left;
  }

  int product(int depth) {
    int left = unary(depth);
    while (peek().kind == Tok::Star || peek().kind == Tok::Slash) {
      Node n;
      n.op = Op::Arith;
      n.tok = take().kind;
      n.a = left;
      n.b = unary(depth);
      left = add(std::move(n));
    }
    return left;
  }

  int unary(int depth) {
    if (depth > kMaxNesting) throw error(peek(), "expression nested too deeply");
    if (peek().kind == Tok::Not || peek().kind == Tok::Minus) {
      Node n;
      n.op = take().kind == Tok::Not ? Op::Not : Op::Neg;
      n.a = unary(depth + 1);
      return add(std::move(n));
    }
    return primary(depth);
  }

  int primary(int depth) {
    const Token& t = peek();
    Node n;
    switch (t.kind) {
      case Tok::Number:
        take();
        n.literal = number(t);
        return add(std::move(n));
      case Tok::String:
        take();
        n.literal = std::string(t.text);
        return add(std::move(n));
      case Tok::True:
      case Tok::False:
        take();
        n.literal = t.kind == Tok::True;
        return add(std::move(n));
      case Tok::Name: {
        take();
        if (t.text.size() == 1) {
          if (t.text[0] == '@') throw error(t, "missing name after '@'");
        }
        if (auto e = bb_.enums().member(t.text)) {
          n.literal = *e;
        } else {
          n.op = Op::Var;
          n.entry = &bb_.entry(t.text);
        }
        return add(std::move(n));
      }
      case Tok::LParen: {
        take();
        const int inner = expression(depth + 1);
        if (peek().kind != Tok::RParen) throw error(peek(), "expected ')'");
        take();
        return inner;
      }
      case Tok::End:
        throw error(t, "expected an expression at the end of the script");
      default:
        throw error(t, "expected an expression, found '" + std::string(t.text) + "'");
    }
  }

  Value number(const Token& t) const {
    const std::string_view s = t.text;
    const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    const bool real = !hex && s.find_first_of(".eE") != std::string_view::npos;
    if (real) {
      double d = 0.0;
      auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
      if (ec == std::errc() && end == s.data() + s.size()) return Value(d);
    } else {
      std::int64_t i = 0;
      const std::string_view digits = hex ? s.substr(2) : s;
      auto [end, ec] =
          std::from_chars(digits.data(), digits.data() + digits.size(), i, hex ? 16 : 10);
      if (ec == std::errc() && end == digits.data() + digits.size()) return Value(i);
    }
    throw error(t, "bad number '" + std::string(s) + "'");
  }

  std::string_view code_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  Blackboard& bb_;
  std::vector<Node>& nodes_;
};

}  // namespace

bool Script::Program::truthy(const SVal& v) const {
  switch (v.type) {
    case Type::Bool:
      return v.b;
    case Type::Int:
    case Type::Enum:
      return v.i != 0;
    case Type::Double:
      return v.d != 0.0;
    case Type::String:
      if (v.s == "true" || v.s == "1") return true;
      if (v.s == "false" || v.s == "0") return false;
      break;
    case Type::Any:
      break;
  }
  runtimeError(code, show(v) + " is not a boolean");
}

SVal Script::Program::arith(Tok op, const SVal& x, const SVal& y) const {
  const auto numeric = [](const SVal& v) { return v.type == Type::Int || v.type == Type::Double; };
  if (!numeric(x) || !numeric(y)) {
    runtimeError(code, "arithmetic needs numbers, got " + show(x) + " and " + show(y));
  }
  SVal out;
  if (x.type == Type::Int && y.type == Type::Int) {
    out.type = Type::Int;
    bool overflow = false;
    switch (op) {
      case Tok::Plus:
        overflow = __builtin_add_overflow(x.i, y.i, &out.i);
        break;
      case Tok::Minus:
        overflow = __builtin_sub_overflow(x.i, y.i, &out.i);
        break;
      case Tok::Star:
        overflow = __builtin_mul_overflow(x.i, y.i, &out.i);
        break;
      default:  // division: exact results stay integers
        if (y.i == 0) runtimeError(code, "division by zero");
        if (y.i == -1 && x.i == std::numeric_limits<std::int64_t>::min()) {
          overflow = true;
        } else if (x.i % y.i == 0) {
          out.i = x.i / y.i;
        } else {
          out.type = Type::Double;
          out.d = static_cast<double>(x.i) / static_cast<double>(y.i);
        }
    }
    if (overflow) runtimeError(code, "integer overflow");
    return out;
  }
  const double a = x.type == Type::Int ? static_cast<double>(x.i) : x.d;
  const double b = y.type == Type::Int ? static_cast<double>(y.i) : y.d;
  out.type = Type::Double;
  switch (op) {
    case Tok::Plus:
      out.d = a + b;
      break;
    case Tok::Minus:
      out.d = a - b;
      break;
    case Tok::Star:
      out.d = a * b;
      break;
    default:
      out.d = a / b;
  }
  return out;
}

namespace {

template <class T>
bool applyCompare(Tok op, const T& a, const T& b) {
  switch (op) {
    case Tok::Eq:
      return a == b;
    case Tok::Ne:
      return !(a == b);
    case Tok::Lt:
      return a < b;
    case Tok::Gt:
      return b < a;
    case Tok::Le:
      return a < b || a == b;
    default:
      return b < a || a == b;
  }
}

bool isNumberLike(Type t) {
  return t == Type::Bool || t == Type::Int || t == Type::Double || t == Type::Enum;
}

}  // namespace

bool Script::Program::compare(Tok op, const SVal& x, const SVal& y) const {
  if (x.type == Type::String && y.type == Type::String) return applyCompare(op, x.s, y.s);
  if (x.type == Type::String || y.type == Type::String) {
    // Mixed: read the string as the other operand's type.
    const SVal& text = x.type == Type::String ? x : y;
    const SVal& other = x.type == Type::String ? y : x;
    SVal converted;
    try {
      converted = view(parseValue(text.s, other.type, other.e));
    } catch (const std::invalid_argument&) {
      runtimeError(code, "cannot compare " + show(x) + " with " + show(y));
    }
    return x.type == Type::String ? compare(op, converted, y) : compare(op, x, converted);
  }
  if (!isNumberLike(x.type) || !isNumberLike(y.type)) {
    runtimeError(code, "cannot compare " + show(x) + " with " + show(y));
  }
  if (x.type == Type::Double || y.type == Type::Double) {
    const auto asDouble = [](const SVal& v) {
      return v.type == Type::Double ? v.d
             : v.type == Type::Bool ? (v.b ? 1.0 : 0.0)
                                    : static_cast<double>(v.i);
    };
    return applyCompare(op, asDouble(x), asDouble(y));
  }
  const auto asInt = [](const SVal& v) { return v.type == Type::Bool ? (v.b ? 1 : 0) : v.i; };
  return applyCompare(op, asInt(x), asInt(y));
}

SVal Script::Program::eval(int index) const {
  const Node& n = nodes[static_cast<std::size_t>(index)];
  switch (n.op) {
    case Op::Literal:
      return view(n.literal);
    case Op::Var:
      if (!n.entry->hasValue()) {
        runtimeError(code, n.entry->declared()
                               ? "variable '" + n.entry->key() + "' has no value"
                               : "unknown variable or enum value '" + n.entry->key() + "'");
      }
      return view(n.entry->value());
    case Op::Not: {
      SVal out;
      out.type = Type::Bool;
      out.b = !truthy(eval(n.a));
      return out;
    }
    case Op::Neg: {
      SVal v = eval(n.a);
      if (v.type == Type::Int) {
        if (v.i == std::numeric_limits<std::int64_t>::min()) runtimeError(code, "integer overflow");
        v.i = -v.i;
      } else if (v.type == Type::Double) {
        v.d = -v.d;
      } else {
        runtimeError(code, "cannot negate " + show(v));
      }
      return v;
    }
    case Op::And:
    case Op::Or: {
      SVal out;
      out.type = Type::Bool;
      const bool left = truthy(eval(n.a));
      out.b = n.op == Op::And ? (left && truthy(eval(n.b))) : (left || truthy(eval(n.b)));
      return out;
    }
    case Op::Arith:
      return arith(n.tok, eval(n.a), eval(n.b));
    case Op::Compare: {
      SVal out;
      out.type = Type::Bool;
      out.b = true;
      SVal left = eval(n.operands[0]);
      for (std::size_t k = 0; k < n.comparisons.size(); ++k) {
        const SVal right = eval(n.operands[k + 1]);
        if (!compare(n.comparisons[k], left, right)) {
          out.b = false;
          break;
        }
        left = right;
      }
      return out;
    }
    case Op::Ternary:
      return truthy(eval(n.a)) ? eval(n.b) : eval(n.c);
    case Op::Assign: {
      Entry& target = *n.entry;
      if (n.tok != Tok::Assign && !target.declared()) {
        runtimeError(code, "variable '" + target.key() + "' does not exist; use ':=' to create it");
      }
      SVal v = eval(n.a);
      if (n.tok != Tok::Assign && n.tok != Tok::Set) {
        if (!target.hasValue()) runtimeError(code, "variable '" + target.key() + "' has no value");
        const Tok op = n.tok == Tok::AddSet   ? Tok::Plus
                       : n.tok == Tok::SubSet ? Tok::Minus
                       : n.tok == Tok::MulSet ? Tok::Star
                                              : Tok::Slash;
        v = arith(op, view(target.value()), v);
      }
      const bool creating = !target.declared();
      try {
        target.assign(materialize(v));
      } catch (const TreeError& e) {
        runtimeError(code, e.detail());
      }
      if (creating) target.markScriptCreated();
      return view(target.value());
    }
  }
  return {};
}

Script::Script(std::unique_ptr<Program> program) : program_(std::move(program)) {}
Script::Script(Script&&) noexcept = default;
Script& Script::operator=(Script&&) noexcept = default;
Script::~Script() = default;

Script Script::compile(std::string_view code, Blackboard& blackboard) {
  auto program = std::make_unique<Program>();
  program->code = std::string(code);
  Parser parser(program->code, Lexer(program->code).run(), blackboard, program->nodes);
  program->statements = parser.program();
  return Script(std::move(program));
}

Value Script::evaluate() const {
  SVal last;
  for (int s : program_->statements) last = program_->eval(s);
  return materialize(last);
}

bool Script::evaluateBool() const {
  SVal last;
  for (int s : program_->statements) last = program_->eval(s);
  return program_->truthy(last);
}

void Script::execute() const {
  for (int s : program_->statements) program_->eval(s);
}

const std::string& Script::code() const {
  return program_->code;
}

}  // namespace vsss::bt
