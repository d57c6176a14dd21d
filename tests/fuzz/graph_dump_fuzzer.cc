// libFuzzer target: the S-Graphs Graph-dump importer on its own (nodes, edges, attributes).
#include "fuzz_support.h"
#include "sgraph/graph_dump_importer.h"
#include "snav/sgraph/yaml_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return snav::fuzz::accept_or_refuse(data, size, [](const std::string& text) {
    snav::sgraph::import_graph_dump(snav::sgraph::parse_last_document(text, "fuzz.yaml"));
  });
}
