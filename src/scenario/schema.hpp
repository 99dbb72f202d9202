#pragma once
// One description of a component's options: the keys it reads (with file:line:key errors and range checks) and
// the same keys written back into a run's scenario.yaml. Registries pair it with a name and a factory.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <any>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gazelab/core/head.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/scenario/yaml_reader.hpp"

namespace gazelab::detail {

// What a reader may consult besides the YAML: the head the scenario runs on (for joint names and parts).
struct ReadContext {
  const YamlReader& r;
  const HeadSpec& head;
};

// What one key is, for `gazelab schema` and docs/scenario-reference.md: its dotted path, type, default (YAML),
// unit and meaning, all from the one description that also reads and writes it.
struct KeyDoc {
  std::string key;
  std::string type;
  std::string fallback;
  std::string unit;
  std::string meaning;
};

template <class T>
class Schema {
 public:
  using Reader = std::function<void(const ReadContext&, const YAML::Node& value, const std::string& key, T&)>;
  using Writer = std::function<void(YAML::Emitter&, const T&)>;

  // Any key: its own reader of the value node and its own writer of the value.
  Schema& custom(std::string key, Reader read, Writer write) {
    fields_.push_back({std::move(key), std::move(read), std::move(write), "see its meaning", {}, {}, {}});
    return *this;
  }

  // The last key's unit and one line of meaning, for `gazelab schema`. An empty unit keeps the builder's (degrees
  // know theirs).
  Schema& doc(std::string unit, std::string meaning) {
    if (!unit.empty()) fields_.back().unit = std::move(unit);
    fields_.back().meaning = std::move(meaning);
    return *this;
  }
  // The last key's type, where the builder cannot tell it (a custom key).
  Schema& type(std::string text) {
    fields_.back().type = std::move(text);
    return *this;
  }

  // The last key's own keys, for the reference: a custom key that reads a mapping with `inner` (what get gives).
  template <class Get, class U>
  Schema& with_keys(Get get, Schema<U> inner) {
    auto shared = std::make_shared<Schema<U>>(std::move(inner));
    fields_.back().expand = [=](const T& o, const std::string& path, std::vector<KeyDoc>& out) {
      shared->describe(get(const_cast<T&>(o)), path + ".", out);
    };
    return type("mapping");
  }

  // Every key with its default (from `defaults`), nested and listed keys under their parent's path.
  void describe(const T& defaults, const std::string& prefix, std::vector<KeyDoc>& out) const {
    for (const auto& f : fields_) {
      YAML::Emitter e;
      e.SetDoublePrecision(6);
      e << YAML::Flow;
      f.write(e, defaults);
      out.push_back({prefix + f.key, f.type, e.c_str(), f.unit, f.meaning});
      if (f.expand) f.expand(defaults, prefix + f.key, out);
    }
  }

  template <class Get>
  Schema& number(std::string key, Get get, std::optional<double> min = std::nullopt,
                 std::optional<double> max = std::nullopt, bool min_exclusive = false) {
    using V = std::remove_reference_t<decltype(get(std::declval<T&>()))>;
    std::string kind = std::is_integral_v<V> ? "whole number" : "number";
    auto bound = [](double v) {
      std::ostringstream o;
      o << v;
      return o.str();
    };
    if (min && max)
      kind += " in " + std::string(min_exclusive ? "(" : "[") + bound(*min) + ", " + bound(*max) + "]";
    else if (min)
      kind += std::string(min_exclusive ? " > " : " >= ") + bound(*min);
    else if (max)
      kind += " <= " + bound(*max);
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) {
          using V = std::remove_reference_t<decltype(get(o))>;
          const double v = c.r.checked(n, k, min, max, min_exclusive);
          if (std::is_integral_v<V> && v != std::floor(v)) c.r.fail(n, k, "expected a whole number, got " + n.Scalar());
          get(o) = static_cast<V>(v);
        },
        [=](YAML::Emitter& out, const T& o) { out << get(const_cast<T&>(o)); });
    return type(kind);
  }

  // A scalar of type V (bool, std::string, ...), `what` naming it in messages.
  template <class V, class Get>
  Schema& scalar(std::string key, Get get, const char* what) {
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) {
          get(o) = c.r.template scalar<V>(n, k, what);
        },
        [=](YAML::Emitter& out, const T& o) { out << get(const_cast<T&>(o)); });
    return type(what);
  }
  template <class Get>
  Schema& flag(std::string key, Get get) {
    return scalar<bool>(std::move(key), get, "true or false");
  }
  template <class Get>
  Schema& text(std::string key, Get get) {
    return scalar<std::string>(std::move(key), get, "a string");
  }

  // Degrees in the file, radians inside.
  template <class Get>
  Schema& degrees(std::string key, Get get) {
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) {
          get(o) = deg2rad(c.r.checked(n, k));
        },
        [=](YAML::Emitter& out, const T& o) { out << rad2deg(get(const_cast<T&>(o))); });
    type("number");
    return doc("deg", "");
  }

  // The name of one of the head's joints.
  template <class Get>
  Schema& joint(std::string key, Get get) {
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) {
          const auto name = c.r.template scalar<std::string>(n, k, "a joint name");
          if (!c.head.joint(name))
            c.r.fail(n, k, "head " + c.head.name + " has no joint '" + name + "' (" + c.head.joint_choices() + ")");
          get(o) = name;
        },
        [=](YAML::Emitter& out, const T& o) { out << get(const_cast<T&>(o)); });
    return type("a joint of the head");
  }

  // One of a fixed set of words, each standing for a value.
  template <class Get, class V>
  Schema& choice(std::string key, Get get, std::vector<std::pair<std::string, V>> words) {
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) {
          const auto w = c.r.template scalar<std::string>(n, k, "a word");
          std::string list;
          for (const auto& [name, v] : words) {
            if (name == w) {
              get(o) = v;
              return;
            }
            list += (list.empty() ? "" : ", ") + name;
          }
          c.r.fail(n, k, "expected " + list + ", got '" + w + "'");
        },
        [=](YAML::Emitter& out, const T& o) {
          for (const auto& [name, v] : words)
            if (get(const_cast<T&>(o)) == v) out << name;
        });
    std::string list;
    for (const auto& [name, v] : words) list += (list.empty() ? "" : " | ") + name;
    return type(list);
  }

  // [x, y] into an Eigen::Vector2d.
  template <class Get>
  Schema& pair(std::string key, Get get) {
    custom(
        key, [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) { get(o) = c.r.pair(n, k); },
        [=](YAML::Emitter& out, const T& o) {
          const Eigen::Vector2d v = get(const_cast<T&>(o));
          out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << YAML::EndSeq;
        });
    return type("[x, y]");
  }

  // A nested mapping described by its own schema.
  template <class Get, class U>
  Schema& nested(std::string key, Get get, Schema<U> inner) {
    auto shared = std::make_shared<Schema<U>>(std::move(inner));
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) { shared->read(c, n, k, get(o)); },
        [=](YAML::Emitter& out, const T& o) { shared->write(out, get(const_cast<T&>(o))); });
    fields_.back().expand = [=](const T& o, const std::string& path, std::vector<KeyDoc>& out) {
      shared->describe(get(const_cast<T&>(o)), path + ".", out);
    };
    return type("mapping");
  }

  // A list of mappings, each read by its own schema; `required` keys must be present in each.
  template <class Get, class U>
  Schema& list(std::string key, Get get, Schema<U> item, std::vector<std::string> required = {}) {
    auto shared = std::make_shared<Schema<U>>(std::move(item));
    custom(
        key,
        [=](const ReadContext& c, const YAML::Node& n, const std::string& k, T& o) {
          if (!n.IsSequence()) c.r.fail(n, k, "expected a list");
          get(o).clear();
          for (size_t i = 0; i < n.size(); ++i) {
            const std::string ik = k + "[" + std::to_string(i) + "]";
            if (!n[i].IsMap()) c.r.fail(n[i], ik, "expected a mapping");
            for (const auto& r : required)
              if (!n[i][r]) c.r.fail(n[i], ik, "needs " + r);
            U u{};
            shared->read(c, n[i], ik, u);
            get(o).push_back(u);
          }
        },
        [=](YAML::Emitter& out, const T& o) {
          out << YAML::BeginSeq;
          for (const auto& u : get(const_cast<T&>(o))) {
            out << YAML::Flow;
            shared->write(out, u);
          }
          out << YAML::EndSeq;
        });
    fields_.back().expand = [=](const T&, const std::string& path, std::vector<KeyDoc>& out) {
      shared->describe(U{}, path + "[].", out);
    };
    return type("list of mappings");
  }

  // Reads the keys of map (refusing any other, except those in also_allowed) into out; keys absent keep out's value.
  void read(const ReadContext& c, const YAML::Node& map, const std::string& path, T& out,
            const std::vector<std::string>& also_allowed = {}) const {
    if (!map.IsMap()) c.r.fail(map, path, "expected a mapping");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const auto key = c.r.key(it->first, path);
      bool known = std::find(also_allowed.begin(), also_allowed.end(), key) != also_allowed.end();
      for (const auto& f : fields_) known = known || f.key == key;
      if (!known) c.r.fail(it->first, YamlReader::join(path, key), "unknown key (known here: " + key_list() + ")");
    }
    for (const auto& f : fields_)
      if (const YAML::Node n = map[f.key]) f.read(c, n, YamlReader::join(path, f.key), out);
  }

  // The keys and values, into an open map.
  void write_keys(YAML::Emitter& out, const T& o) const {
    for (const auto& f : fields_) {
      out << YAML::Key << f.key << YAML::Value;
      f.write(out, o);
    }
  }
  void write(YAML::Emitter& out, const T& o) const {
    out << YAML::BeginMap;
    write_keys(out, o);
    out << YAML::EndMap;
  }

  std::string key_list() const {
    std::string list;
    for (const auto& f : fields_) list += (list.empty() ? "" : ", ") + f.key;
    return list;
  }

 private:
  struct Field {
    std::string key;
    Reader read;
    Writer write;
    std::string type;
    std::string unit;
    std::string meaning;
    std::function<void(const T&, const std::string&, std::vector<KeyDoc>&)> expand;  // nested and listed keys
  };
  std::vector<Field> fields_;
};

}  // namespace gazelab::detail
