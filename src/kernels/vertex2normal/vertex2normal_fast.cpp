// PLACEHOLDER: forwards to ref until the fast schedule of vertex2normal is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& vertex) {
  ref::vertex2normal(out, vertex);
}

}  // namespace hf::fast
