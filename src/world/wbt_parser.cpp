#include "world/wbt_parser.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>
#include <map>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace swarmmap::world::wbt {

const Field* Node::field(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

namespace {

enum class Tok { Id, Number, String, LBrace, RBrace, LBracket, RBracket, End };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  double number = 0.0;
  int line = 0;
};

// VRML97 identifiers exclude these and white space / control characters (section 5.3).
bool id_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u <= 0x20 || u == 0x7f) return false;
  switch (c) {
    case '"':
    case '#':
    case '\'':
    case ',':
    case '[':
    case '\\':
    case ']':
    case '{':
    case '}':
      return false;
    default:
      return true;
  }
}

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& path) : s_(text), path_(path) {}

  Token next() {
    skip();
    Token t;
    t.line = line_;
    if (pos_ >= s_.size()) return t;
    const char c = s_[pos_];
    switch (c) {
      case '{':
        ++pos_;
        t.kind = Tok::LBrace;
        return t;
      case '}':
        ++pos_;
        t.kind = Tok::RBrace;
        return t;
      case '[':
        ++pos_;
        t.kind = Tok::LBracket;
        return t;
      case ']':
        ++pos_;
        t.kind = Tok::RBracket;
        return t;
      case '"':
        return string_token(t);
      default:
        break;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin || id_char(*end))  // "*end" is '\0' at the end of the text
        throw Error(path_, line_, fmt::format("malformed number {}", quote_text(word())));
      t.kind = Tok::Number;
      t.number = v;
      t.text.assign(begin, static_cast<std::size_t>(end - begin));
      pos_ = static_cast<std::size_t>(end - s_.c_str());
      return t;
    }
    if (!id_char(c))
      throw Error(path_, line_,
                  fmt::format("unexpected character {}", quote_text(std::string(1, c))));
    t.kind = Tok::Id;
    t.text = word();
    return t;
  }

 private:
  void skip() {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      } else if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  std::string word() {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && id_char(s_[pos_])) ++pos_;
    return s_.substr(b, pos_ - b);
  }
  Token string_token(Token t) {
    ++pos_;
    t.kind = Tok::String;
    while (true) {
      if (pos_ >= s_.size()) throw Error(path_, t.line, "string is not closed (missing '\"')");
      const char c = s_[pos_++];
      if (c == '"') break;
      if (c == '\\' && pos_ < s_.size()) {
        t.text += s_[pos_++];
        continue;
      }
      if (c == '\n') ++line_;
      t.text += c;
    }
    // Webots strings are UTF-8; names and titles end up in JSON and on terminals.
    const std::size_t bad = first_invalid_utf8(t.text);
    if (bad != t.text.size())
      throw Error(
          path_, t.line,
          fmt::format("string {} is not valid UTF-8 (byte {})", quote_text(t.text), bad + 1));
    return t;
  }

  const std::string& s_;
  const std::string& path_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& path) : lex_(text, path), path_(path) {
    advance();
  }

  Document document() {
    Document doc;
    doc.path = path_;
    while (cur_.kind != Tok::End) {
      if (cur_.kind == Tok::Id && (cur_.text == "EXTERNPROTO" || cur_.text == "IMPORTABLE")) {
        if (cur_.text == "IMPORTABLE") {
          advance();
          if (cur_.kind != Tok::Id || cur_.text != "EXTERNPROTO")
            throw fail("expected EXTERNPROTO after IMPORTABLE");
        }
        advance();
        if (cur_.kind != Tok::String)
          throw fail("expected the PROTO's URL string after EXTERNPROTO");
        doc.externprotos.push_back(cur_.text);
        advance();
        continue;
      }
      doc.nodes.push_back(node());
    }
    return doc;
  }

 private:
  void advance() { cur_ = lex_.next(); }
  Error fail(const std::string& what) const { return Error(path_, cur_.line, what); }
  std::string describe() const {
    switch (cur_.kind) {
      case Tok::End:
        return "the end of the file";
      case Tok::LBrace:
        return "'{'";
      case Tok::RBrace:
        return "'}'";
      case Tok::LBracket:
        return "'['";
      case Tok::RBracket:
        return "']'";
      case Tok::String:
        return fmt::format("the string {}", quote_text(cur_.text));
      default:
        return quote_text(cur_.text);
    }
  }

  NodePtr node() {
    if (++depth_ > 200) throw fail("nodes nested more than 200 deep");
    struct DepthGuard {
      int& d;
      ~DepthGuard() { --d; }
    } guard{depth_};
    if (cur_.kind != Tok::Id) throw fail(fmt::format("expected a node, found {}", describe()));
    if (cur_.text == "USE") {
      advance();
      if (cur_.kind != Tok::Id) throw fail("expected a DEF name after USE");
      const auto it = defs_.find(cur_.text);
      if (it == defs_.end())
        throw fail(fmt::format("USE {} before any DEF of that name", quote_text(cur_.text)));
      advance();
      return it->second;
    }
    std::string def;
    if (cur_.text == "DEF") {
      advance();
      if (cur_.kind != Tok::Id) throw fail("expected a name after DEF");
      def = cur_.text;
      advance();
      if (cur_.kind != Tok::Id) throw fail(fmt::format("expected a node type after DEF {}", def));
    }
    auto n = std::make_shared<Node>();
    n->type = cur_.text;
    n->def_name = def;
    n->line = cur_.line;
    advance();
    if (cur_.kind != Tok::LBrace)
      throw fail(fmt::format("expected '{{' after node type {}, found {}", n->type, describe()));
    advance();
    while (cur_.kind != Tok::RBrace) {
      if (cur_.kind != Tok::Id)
        throw fail(fmt::format("expected a field name or '}}' in {} (line {}), found {}", n->type,
                               n->line, describe()));
      Field f;
      f.name = cur_.text;
      f.line = cur_.line;
      advance();
      f.value = value(f.name);
      n->fields.push_back(std::move(f));
    }
    advance();
    // VRML: a USE refers to the latest DEF of the name, which may be redefined later.
    if (!def.empty()) defs_[def] = n;
    return n;
  }

  bool scalar_id() const {
    return cur_.kind == Tok::Id && (cur_.text == "TRUE" || cur_.text == "FALSE");
  }
  // Identifier followed by '{' starts a node; DEF/USE too. Without a lookahead token we decide
  // by the identifier: field names never start a value, node types always do.
  bool starts_node() const { return cur_.kind == Tok::Id && !scalar_id() && cur_.text != "NULL"; }

  void add_scalar(Value& v) {
    switch (cur_.kind) {
      case Tok::Number:
        v.numbers.push_back(cur_.number);
        break;
      case Tok::String:
        v.strings.push_back(cur_.text);
        break;
      default:
        v.bools.push_back(cur_.text == "TRUE");
        break;
    }
    advance();
  }

  Value value(const std::string& field) {
    Value v;
    v.line = cur_.line;
    if (cur_.kind == Tok::LBracket) {
      v.is_list = true;
      advance();
      while (cur_.kind != Tok::RBracket) {
        if (cur_.kind == Tok::End)
          throw Error(
              path_, v.line,
              fmt::format("list of field {} is not closed (missing ']')", quote_text(field)));
        if (cur_.kind == Tok::Number || cur_.kind == Tok::String || scalar_id())
          add_scalar(v);
        else if (starts_node())
          v.nodes.push_back(node());
        else
          throw fail(
              fmt::format("unexpected {} in the list of field {}", describe(), quote_text(field)));
      }
      advance();
      return v;
    }
    if (cur_.kind == Tok::Id && cur_.text == "NULL") {
      v.is_null = true;
      advance();
      return v;
    }
    if (cur_.kind == Tok::Number || cur_.kind == Tok::String || scalar_id()) {
      while (cur_.kind == Tok::Number || cur_.kind == Tok::String || scalar_id()) add_scalar(v);
      return v;
    }
    if (starts_node()) {
      v.nodes.push_back(node());
      return v;
    }
    throw fail(
        fmt::format("expected a value for field {}, found {}", quote_text(field), describe()));
  }

  Lexer lex_;
  const std::string& path_;
  Token cur_;
  std::map<std::string, NodePtr> defs_;
  int depth_ = 0;
};

}  // namespace

Document parse_wbt(const std::string& text, const std::string& path) {
  if (text.rfind("#VRML", 0) != 0)
    throw Error(path, 1, "not a Webots world (expected a first line like '#VRML_SIM R2023a utf8')");
  Parser p(text, path);
  Document doc = p.document();
  doc.path = path;
  doc.header = text.substr(0, text.find('\n'));
  return doc;
}

Document load_wbt(const std::string& path) {
  return parse_wbt(read_file(path), path);
}

}  // namespace swarmmap::world::wbt
