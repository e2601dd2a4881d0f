// A reader for Webots world files (.wbt, VRML97-style text): a tokenizer and a recursive node
// parser with DEF/USE. It knows no node types: every node is its type name, its fields and the
// line it starts on; wbt_world.hpp gives them meaning. Grammar (VRML97 section 5, as Webots
// writes it): node = [DEF name] Type { field* } | USE name; field = name value; value = node |
// NULL | [ item* ] | scalar+ (numbers, "strings", TRUE/FALSE). `#` starts a comment, commas are
// white space, EXTERNPROTO / IMPORTABLE EXTERNPROTO lines are read and kept.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmmap::world::wbt {

struct Node;
using NodePtr = std::shared_ptr<const Node>;

/// One field value: scalars in file order, or nodes (an SFNode, or the nodes of an MFNode list).
struct Value {
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<bool> bools;
  std::vector<NodePtr> nodes;
  bool is_list = false;  ///< written in [ ]
  bool is_null = false;  ///< NULL
  int line = 0;
};

struct Field {
  std::string name;
  Value value;
  int line = 0;
};

struct Node {
  std::string type;      ///< "Robot", "Transform", "Wall", ...
  std::string def_name;  ///< DEF name, or empty
  int line = 0;          ///< line of the type name
  std::vector<Field> fields;
  /// The field named `name`, or nullptr.
  const Field* field(const std::string& name) const;
};

struct Document {
  std::string path;
  std::string header;  ///< first line, "#VRML_SIM R2023a utf8"
  std::vector<std::string> externprotos;
  std::vector<NodePtr> nodes;  ///< top-level nodes in file order
};

/// Parses .wbt text; `path` names the file in Errors, which carry the line of the fault.
Document parse_wbt(const std::string& text, const std::string& path);
Document load_wbt(const std::string& path);

}  // namespace swarmmap::world::wbt
