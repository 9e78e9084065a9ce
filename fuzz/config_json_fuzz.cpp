// The JSON config (`run --config`), then the validation every run applies to it.
#include "fuzz_util.hpp"
#include "hlsfusion/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hf;
  const fuzz::fs::path file = fuzz::scratch("config_json") / "c.json";
  fuzz::write_file(file, data, size);
  fuzz::expect_input_errors_only([&] {
    Config c;
    load_config_file(file.string(), c);
    c.validate();
  });
  return 0;
}
