#include "snav/eval/result_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <stdexcept>

#include "snav/sgraph/scene_error.h"

namespace snav::eval {

namespace {

constexpr int kMaxDepth = 32;  // a result nests 4 deep; anything far deeper is not one

// The deepest nesting of arrays and objects in `line`, strings skipped; stops counting
// past kMaxDepth, so a hostile line costs one pass and no recursion.
int nesting(const std::string& line) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char ch : line) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > deepest && (deepest = depth) > kMaxDepth) return deepest;
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return deepest;
}

const char* type_name(nlohmann::json::value_t t) {
  using V = nlohmann::json::value_t;
  switch (t) {
    case V::string:
      return "a string";
    case V::boolean:
      return "true or false";
    case V::object:
      return "an object";
    case V::array:
      return "an array";
    default:
      return "a number";
  }
}

bool has_type(const nlohmann::json& v, nlohmann::json::value_t t) {
  using V = nlohmann::json::value_t;
  if (t == V::number_float) return v.is_number();
  return v.type() == t;
}

// The first of `fields` that `obj` holds with another type (number_float: any number), named
// `where` + key; empty when none. A field that is absent is not a problem.
std::string typed(const nlohmann::json& obj, const std::string& where,
                  std::initializer_list<std::pair<const char*, nlohmann::json::value_t>> fields) {
  for (const auto& [key, type] : fields)
    if (const auto f = obj.find(key); f != obj.end() && !has_type(*f, type))
      return "`" + where + key + "` is not " + type_name(type);
  return {};
}

}  // namespace

std::string result_shape_problem(const nlohmann::json& j) {
  using V = nlohmann::json::value_t;
  if (!j.is_object()) return "is not a JSON object";
  // The fields the campaign's readers (verdicts, reports, resume, merge) rely on.
  for (const char* key : {"case", "pass", "status"})
    if (!j.contains(key)) return std::string("has no `") + key + "`";
  if (std::string why = typed(j, "",
                              {{"case", V::string},
                               {"pass", V::boolean},
                               {"failure", V::string},
                               {"status", V::string},
                               {"message", V::string},
                               {"mode", V::string},
                               {"fingerprint", V::string},
                               {"media", V::object},
                               {"media_error", V::string},
                               {"wall", V::object},
                               {"baseline", V::array},
                               {"provenance", V::object},
                               {"route_existed", V::boolean}});
      !why.empty())
    return why;
  if (const auto c = j.find("contacts");
      c != j.end() && !(c->is_number_integer() && c->get<long long>() >= 0))
    return "`contacts` is not a count";
  if (const auto it = j.find("media"); it != j.end())
    for (const auto& [k, v] : it->items())
      if (!v.is_string()) return "`media." + k + "` is not a string";
  // Wall-clock seconds: one figure, or one a replan.
  if (const auto it = j.find("wall"); it != j.end())
    for (const auto& [k, v] : it->items()) {
      bool ok = v.is_number() || v.is_array();
      if (v.is_array())
        for (const nlohmann::json& x : v) ok = ok && x.is_number();
      if (!ok) return "`wall." + k + "` is not a number or a list of numbers";
    }
  // The nested parts the stress verdicts and summary read: each is optional, but typed.
  if (const auto p = j.find("perception"); p != j.end()) {
    if (!p->is_object()) return "`perception` is not an object";
    if (std::string why = typed(*p, "perception.",
                                {{"false_detections", V::number_float},
                                 {"detections", V::array},
                                 {"replans", V::array}});
        !why.empty())
      return why;
    for (const char* list : {"detections", "replans"})
      if (const auto l = p->find(list); l != p->end())
        for (const nlohmann::json& e : *l) {
          const std::string where = std::string("perception.") + list + "[].";
          if (!e.is_object()) return "`perception." + std::string(list) + "` holds a non-object";
          if (std::string why = typed(e, where,
                                      {{"latency_s", V::number_float},
                                       {"solved", V::number_float},
                                       {"reused", V::number_float},
                                       {"status", V::string},
                                       {"length_m", V::number_float},
                                       {"scratch_length_m", V::number_float}});
              !why.empty())
            return why;
        }
  }
  if (const auto d = j.find("detour"); d != j.end()) {
    if (!d->is_object()) return "`detour` is not an object";
    if (std::string why = typed(*d, "detour.", {{"ratio", V::number_float}}); !why.empty())
      return why;
  }
  if (const auto it = j.find("baseline"); it != j.end())
    for (const nlohmann::json& d : *it) {
      if (!d.is_object() || !d.contains("metric"))
        return "`baseline` holds an entry without a metric";
      if (std::string why = typed(d, "baseline[].",
                                  {{"metric", V::string},
                                   {"value", V::string},
                                   {"baseline", V::string},
                                   {"ok", V::boolean}});
          !why.empty())
        return why;
    }
  return {};
}

std::map<std::string, CaseResult> read_results(const std::string& path, std::size_t* skipped) {
  std::map<std::string, CaseResult> out;
  if (skipped) *skipped = 0;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return out;  // no file yet: no results
  if (!S_ISREG(st.st_mode))
    throw sgraph::SceneError({path, 0}, "results", "is not a regular file",
                             "give a campaign folder whose results.jsonl is a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sgraph::SceneError({path, 0}, "results", "cannot be read", "check permissions");
  std::string line;
  int n = 0;
  std::map<std::string, int> first_line;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    // Only the last line may lack its newline: a kill cut it off while it was written.
    const bool cut_off = in.eof();
    const auto refuse = [&](const std::string& why) {
      if (cut_off) {
        if (skipped) ++*skipped;
        return;
      }
      throw sgraph::SceneError({path, n}, "result", why,
                               "delete the line (its case runs again with --resume), or start "
                               "the campaign again without --resume");
    };
    if (nesting(line) > kMaxDepth) {
      refuse("nests deeper than " + std::to_string(kMaxDepth) + " levels: not a result");
      continue;
    }
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) {
      refuse("is not JSON");
      continue;
    }
    CaseResult r;
    try {
      r = CaseResult::from_json(j);
    } catch (const std::invalid_argument& e) {
      refuse(e.what());
      continue;
    }
    const std::string id = r.case_id;
    if (const auto it = first_line.find(id); it != first_line.end()) {
      refuse("case '" + id + "' is also at line " + std::to_string(it->second) +
             ": one result a case");
      continue;
    }
    first_line[id] = n;
    out[id] = std::move(r);
  }
  return out;
}

}  // namespace snav::eval
