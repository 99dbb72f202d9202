#pragma once
// A registry of one kind of component: each name with its options' schema, its defaults and its factory.

#include <any>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gazelab/scenario/components.hpp"
#include "schema.hpp"

namespace gazelab::detail {

struct NoTraits {};

// What a kind of component tells the loop about one of its members, from its options.
struct TrackerTraits {
  std::function<bool(const std::any&)> every_camera = [](const std::any&) { return false; };
  bool needs_truth = false;  // it reads the simulator's ground truth (to report it, or to start on it)
  // The image width it works at, given the camera's.
  std::function<int(const std::any&, int)> working_width = [](const std::any&, int w) { return w; };
};
struct ControllerTraits {
  // The joints it asks for, by part and axis; its factory finds them resolved, in this order, in ctx.needed.
  std::function<std::vector<JointNeed>(const std::any&)> needs = [](const std::any&) {
    return std::vector<JointNeed>{};
  };
  std::function<bool(const std::any&)> wants_disparity = [](const std::any&) { return false; };
  // The mode of the commands it sends.
  std::function<CommandMode(const std::any&)> command_mode = [](const std::any&) { return CommandMode::position; };
  // What `check` says about it for a head and a loop (latency, frame period): a design figure, a warning.
  std::function<std::vector<std::string>(const std::any&, const HeadSpec&, double, double)> notes =
      [](const std::any&, const HeadSpec&, double, double) { return std::vector<std::string>{}; };
  // Joints it commands by name (besides those its needs resolve to).
  std::function<std::vector<JointName>(const std::any&)> named_joints = [](const std::any&) {
    return std::vector<JointName>{};
  };
};

template <class Made, class Ctx, class Traits = NoTraits>
class Registry {
 public:
  struct Entry {
    Traits traits;
    std::string name;
    std::string summary;
    std::function<std::any()> defaults;
    // Reads the options from a mapping that also holds the keys in `extra` (the name's own key).
    std::function<void(const ReadContext&, const YAML::Node&, const std::string&, std::any&,
                       const std::vector<std::string>& extra)>
        read;
    std::function<void(YAML::Emitter&, const std::any&)> write_keys;
    std::function<std::vector<KeyDoc>()> keys;  // every option key with its default, for `gazelab schema`
    std::function<Made(const std::any&, const Ctx&)> make;
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  template <class O>
  Entry& add(std::string name, std::string summary, O defaults, Schema<O> schema,
             std::function<Made(const O&, const Ctx&)> make) {
    auto s = std::make_shared<Schema<O>>(std::move(schema));
    Entry e;
    e.name = std::move(name);
    e.summary = std::move(summary);
    e.defaults = [defaults] { return std::any(defaults); };
    e.read = [s](const ReadContext& c, const YAML::Node& n, const std::string& key, std::any& o,
                 const std::vector<std::string>& extra) { s->read(c, n, key, std::any_cast<O&>(o), extra); };
    e.write_keys = [s](YAML::Emitter& out, const std::any& o) { s->write_keys(out, std::any_cast<const O&>(o)); };
    e.keys = [s, defaults] {
      std::vector<KeyDoc> out;
      s->describe(defaults, "", out);
      return out;
    };
    e.make = [make](const std::any& o, const Ctx& ctx) { return make(std::any_cast<const O&>(o), ctx); };
    entries_.push_back(std::move(e));
    return entries_.back();
  }

  const Entry* find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  Entry& at(const std::string& name) { return const_cast<Entry&>(static_cast<const Registry&>(*this).at(name)); }
  const Entry& at(const std::string& name) const {
    if (const Entry* e = find(name)) return *e;
    throw std::invalid_argument("unknown " + kind_ + " '" + name + "' (known: " + list() + ")");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    return out;
  }
  std::string list() const {
    std::string s;
    for (const auto& e : entries_) s += (s.empty() ? "" : ", ") + e.name;
    return s;
  }

  ComponentChoice defaults(const std::string& name) const {
    const Entry& e = at(name);
    return {e.name, e.defaults(), 0};
  }

  // "key: NAME" or "key: {type: NAME, option: value, ...}"; an absent type is `fallback`.
  ComponentChoice read(const ReadContext& c, const YAML::Node& n, const std::string& key,
                       const std::string& fallback) const {
    const YAML::Node type_node = n.IsMap() ? n["type"] : n;
    std::string type = fallback;
    if (type_node) type = c.r.template scalar<std::string>(type_node, n.IsMap() ? key + ".type" : key, "a name");
    const Entry* e = find(type);
    if (!e)
      c.r.fail(type_node ? type_node : n, n.IsMap() ? key + ".type" : key,
               "unknown " + kind_ + " '" + type + "' (known: " + list() + ")");
    ComponentChoice choice{e->name, e->defaults(), YamlReader::line(type_node ? type_node : n)};
    if (n.IsMap()) e->read(c, n, key, choice.options, {"type"});
    return choice;
  }

  void write(YAML::Emitter& out, const ComponentChoice& choice) const {
    out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << choice.type;
    at(choice.type).write_keys(out, choice.options);
    out << YAML::EndMap;
  }

  Made make(const ComponentChoice& choice, const Ctx& ctx) const { return at(choice.type).make(choice.options, ctx); }
  const Traits& traits_of(const ComponentChoice& choice) const { return at(choice.type).traits; }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

using TrackerRegistry = Registry<std::unique_ptr<Tracker>, TrackerContext, TrackerTraits>;
using ControllerRegistry = Registry<std::unique_ptr<GazeController>, ControllerContext, ControllerTraits>;
using StimulusRegistry = Registry<StimulusSpec, DistractorSpec>;
using ActuatorModelRegistry = Registry<std::unique_ptr<JointDrive>, DriveContext>;

// The scenario file's own keys (components' options aside), with the defaults of a Scenario{}.
std::vector<KeyDoc> scenario_keys();

const TrackerRegistry& trackers();
const ControllerRegistry& controllers();
const StimulusRegistry& stimuli();
const ActuatorModelRegistry& actuator_models();

}  // namespace gazelab::detail
