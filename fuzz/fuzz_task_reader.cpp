// libFuzzer: bytes -> task-file text -> parse_task, and when it parses the
// geometry checks of `fineplan`'s load_model (ContactModel, then
// validate_task_geometry). A TaskError is a refusal and fine; any other
// exception, a crash, a leak, UB or a hang is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "cspace/contact_model.h"
#include "cspace/validate.h"
#include "io/task_yaml.h"
#include "kernel/task.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fineplan;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ContactModel model(parse_task(text, "fuzz.yaml"));
    validate_task_geometry(model);
  } catch (const TaskError& e) {
    // Refused: the message must still name the file (INTERFACE §1).
    if (std::string(e.what()).rfind("fuzz.yaml:", 0) != 0) {
      std::fprintf(stderr, "refusal without the file name: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    // Caught here (not left to std::terminate) so the report names the type.
    std::fprintf(stderr, "uncaught %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
