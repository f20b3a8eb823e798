#pragma once
// Config keys declared once (internal to app/explore; the declarations are in run_config_keys.cpp): each key
// with the member it sets, its unit and its doc, each nested struct as a group named as the member, so that the
// YAML reader, its errors, the names of validation errors and `omnitopo config --print` all come from one list,
// nested as the structs nest.

#include <charconv>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

namespace omnitopo::explore::config {

/// A declared group (a struct member that is a struct) or key (a member that holds a value).
struct Node {
  std::string name;                   ///< the YAML key
  std::string unit;                   ///< key: "m", "m/s", "s", "deg", ... or empty
  std::string doc;                    ///< one line for a person
  std::vector<std::string> aliases;   ///< group: other names its struct's validate() gives it in errors
  std::vector<Node> children;         ///< group: its keys and groups in declaration order
  std::function<void*(void*)> enter;  ///< group: the member struct inside the parent object
  /// key: reads the YAML value into the member of the parent object; the error message when it cannot.
  std::function<std::optional<std::string>(void*, const YAML::Node&)> read;
  std::function<std::string(const void*)> text;     ///< key: the member's value as YAML text
  std::function<nlohmann::json(const void*)> json;  ///< key: the member's value as JSON
  std::vector<std::string> choices;                 ///< key of an enum: its names
  bool isGroup() const { return static_cast<bool>(enter); }
};

/// Shortest text that reads back to the same double.
inline std::string numberText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// A string as a double-quoted YAML scalar (an empty one would read back as null).
inline std::string quoted(const std::string& v) {
  std::string out = "\"";
  for (const char c : v) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// Declares the members of struct S inside a group node.
template <class S>
class Group {
 public:
  explicit Group(Node& node) : node_(node) {}

  /// A value member: double, bool, an integer type or a string.
  template <class T>
  Group& key(std::string name, T S::*member, std::string unit, std::string doc) {
    Node n{std::move(name), std::move(unit), std::move(doc), {}, {}, {}, {}, {}, {}, {}};
    n.read = [member](void* parent, const YAML::Node& v) -> std::optional<std::string> {
      T& field = static_cast<S*>(parent)->*member;
      try {
        field = v.as<T>();
      } catch (const YAML::Exception&) {
        return "cannot read '" + (v.IsScalar() ? v.Scalar() : std::string("a non-scalar")) + "' as " + typeName<T>();
      }
      return std::nullopt;
    };
    n.text = [member](const void* parent) {
      const T& field = static_cast<const S*>(parent)->*member;
      if constexpr (std::is_same_v<T, bool>)
        return std::string(field ? "true" : "false");
      else if constexpr (std::is_same_v<T, std::string>)
        return quoted(field);
      else if constexpr (std::is_floating_point_v<T>)
        return numberText(field);
      else
        return std::to_string(field);
    };
    n.json = [member](const void* parent) { return nlohmann::json(static_cast<const S*>(parent)->*member); };
    node_.children.push_back(std::move(n));
    return *this;
  }

  /// An enum member, read and printed by name.
  template <class E>
  Group& choice(std::string name, E S::*member, std::vector<std::pair<std::string, E>> options, std::string doc) {
    Node n{std::move(name), "", std::move(doc), {}, {}, {}, {}, {}, {}, {}};
    for (const auto& [k, e] : options) n.choices.push_back(k);
    auto nameOf = [options, member](const void* parent) {
      const E field = static_cast<const S*>(parent)->*member;
      for (const auto& [k, e] : options)
        if (e == field) return k;
      return std::string("?");
    };
    n.read = [options, member](void* parent, const YAML::Node& v) -> std::optional<std::string> {
      const std::string s = v.IsScalar() ? v.Scalar() : "";
      for (const auto& [k, e] : options)
        if (k == s) {
          static_cast<S*>(parent)->*member = e;
          return std::nullopt;
        }
      std::string list;
      for (const auto& [k, e] : options) list += (list.empty() ? "" : ", ") + k;
      return "'" + s + "' is not one of: " + list;
    };
    n.text = nameOf;
    n.json = [nameOf](const void* parent) { return nlohmann::json(nameOf(parent)); };
    node_.children.push_back(std::move(n));
    return *this;
  }

  /// A struct member, its own members declared by body(Group<C>&); aliases: other names its validate() uses.
  template <class C, class Body>
  Group& group(std::string name, C S::*member, std::string doc, Body body, std::vector<std::string> aliases = {}) {
    Node n{std::move(name), "", std::move(doc), std::move(aliases), {}, {}, {}, {}, {}, {}};
    n.enter = [member](void* parent) -> void* { return &(static_cast<S*>(parent)->*member); };
    Group<C> g(n);
    body(g);
    node_.children.push_back(std::move(n));
    return *this;
  }

 private:
  template <class T>
  static std::string typeName() {
    if constexpr (std::is_same_v<T, bool>)
      return "true or false";
    else if constexpr (std::is_same_v<T, std::string>)
      return "text";
    else if constexpr (std::is_floating_point_v<T>)
      return "a number";
    else if constexpr (std::is_unsigned_v<T>)
      return "a whole number ≥ 0";
    else
      return "a whole number";
  }
  Node& node_;
};

/// The declared tree of RunConfig (run_config_keys.cpp): its children are the YAML's top-level sections.
const Node& runConfigTree();

}  // namespace omnitopo::explore::config
