// Structure-aware mutation of JSON inputs (libFuzzer's LLVMFuzzerCustomMutator): an input that
// parses is changed as a tree — a node replaced by an edge value or by a baseline subtree, a key
// from the configuration added, renamed, duplicated or removed, an element copied or dropped,
// a subtree nested — so that mutations reach validation instead of stopping at the JSON syntax.
// An input that does not parse gets libFuzzer's byte mutation.

#include <cstring>
#include <random>
#include <vector>

#include "fuzz/mutation_support.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

using dctsync::config::Json;
using namespace dctsync::fuzz;

void CollectNodes(Json& j, std::vector<Json*>& out) {
  out.push_back(&j);
  if (j.is_structured())
    for (auto& child : j) CollectNodes(child, out);
}

const std::string& AnyKey(std::minstd_rand& random) {
  const auto& paths = BaselineLeafPaths();
  static std::vector<std::string> keys = [&] {
    std::vector<std::string> out;
    for (const auto& p : paths) {
      std::size_t start = 0;
      for (std::size_t dot; (dot = p.find('.', start)) != std::string::npos; start = dot + 1)
        out.push_back(p.substr(start, dot - start));
      out.push_back(p.substr(start));
    }
    return out;
  }();
  return keys[random() % keys.size()];
}

// Returns the text of one mutation of `document`; a duplicated key is written into the text.
std::string Mutate(Json document, std::minstd_rand& random) {
  std::vector<Json*> nodes;
  CollectNodes(document, nodes);
  Json& node = *nodes[random() % nodes.size()];
  const auto& paths = BaselineLeafPaths();
  switch (random() % 8) {
    case 0: node = EdgeValue(random, node); break;
    case 1: {  // a valid subtree of the baseline in its place, or the whole path from the top
      const std::string& path = paths[random() % paths.size()];
      const std::string head = path.substr(0, path.find('.'));
      if (document.is_object() && random() % 2) document[head] = BaselineAt(head);
      else node = BaselineAt(path);
      break;
    }
    case 2:
      if (node.is_object()) node[AnyKey(random)] = EdgeValue(random, nullptr);
      else node = Json::object({{AnyKey(random), node}});
      break;
    case 3:
      if (node.is_object() && !node.empty()) node.erase(node.begin());
      else if (node.is_array() && !node.empty()) node.erase(node.begin() + static_cast<long>(random() % node.size()));
      break;
    case 4:
      if (node.is_array() && !node.empty()) node.push_back(node[random() % node.size()]);
      else node = Json::array({node});
      break;
    case 5: {  // the same key twice in one object
      std::string text = document.dump();
      const std::string key = "\"" + AnyKey(random) + "\":";
      const auto brace = text.find('{');
      if (brace != std::string::npos) text.insert(brace + 1, key + "1," + key + "2" + (text[brace + 1] == '}' ? "" : ","));
      return text;
    }
    case 6: {  // a copy of another node (a scalar, so that the tree stays small)
      const Json& other = *nodes[random() % nodes.size()];
      if (!other.is_structured()) node = Json(other);
      break;
    }
    default: {  // a whole top-level group of the baseline
      const std::string& path = paths[random() % paths.size()];
      document = Json::object({{path.substr(0, path.find('.')), BaselineAt(path.substr(0, path.find('.')))}});
    }
  }
  return document.dump();
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  std::minstd_rand random(seed);
  const char* text = reinterpret_cast<const char*>(data);
  const Json document = Json::parse(text, text + size, nullptr, false);
  if (document.is_discarded() || random() % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);
  const std::string mutated = Mutate(document, random);
  if (mutated.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, mutated.data(), mutated.size());
  return mutated.size();
}
