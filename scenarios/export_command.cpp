#include "scenarios/export_command.hpp"

#include "engine/body/mjcf_export.hpp"
#include "engine/common/atomic_file.hpp"
#include "scenarios/model_loader.hpp"

namespace felis::scenarios {

std::string run_export(const ExportOptions& options) {
  const body::ModelSpec model = load_model(options.mjcf_model);
  const std::string document = body::mjcf_document(model, body::WorldSpec{});
  if (!options.out.empty()) write_file_atomically(options.out, document);
  return document;
}

}  // namespace felis::scenarios
