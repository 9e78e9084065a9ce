// TUM trajectory files: "timestamp tx ty tz qx qy qz qw", camera to world.
#include "io/trajectory_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/file_closer.hpp"
#include "io/text_table.hpp"

namespace hf::io {

Trajectory read_tum_trajectory(const std::string& path) {
  Trajectory traj;
  for (const TextLine& line : read_text_table(path)) {
    if (line.fields.size() != 8) {
      throw InputError(where(path, line.number) + "expected 8 fields 'timestamp tx ty tz qx qy qz qw', got " +
                       std::to_string(line.fields.size()));
    }
    static const char* const kNames[8] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
    double v[8];
    for (int i = 0; i < 8; ++i) v[i] = parse_number(line.fields[i], path, line.number, kNames[i]);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-12) throw InputError(where(path, line.number) + "zero quaternion");
    q.normalize();
    TimedPose p;
    p.timestamp_s = v[0];
    p.pose.topLeftCorner<3, 3>() = q.toRotationMatrix();
    p.pose.topRightCorner<3, 1>() = Eigen::Vector3d(v[1], v[2], v[3]);
    traj.push_back(p);
  }
  if (traj.empty()) {
    throw InputError(path + ": no poses (expected lines 'timestamp tx ty tz qx qy qz qw')");
  }
  return traj;
}

namespace {

constexpr const char* kHeader = "# timestamp tx ty tz qx qy qz qw (camera to world)\n";

void print_pose(std::FILE* f, const TimedPose& p) {
  Eigen::Quaterniond q(Eigen::Matrix3d(p.pose.topLeftCorner<3, 3>()));
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // q and -q are the same rotation; pick one
  const Eigen::Vector3d t = p.pose.topRightCorner<3, 1>();
  // %.12g: the file round-trips a Matrix4d to ~1e-11, not only to float precision.
  std::fprintf(f, "%.6f %.12g %.12g %.12g %.12g %.12g %.12g %.12g\n", p.timestamp_s, t.x(), t.y(), t.z(), q.x(), q.y(),
               q.z(), q.w());
}

}  // namespace

TumTrajectoryWriter::TumTrajectoryWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  std::fputs(kHeader, file_);
  check();
}

TumTrajectoryWriter::~TumTrajectoryWriter() {
  if (file_) std::fclose(file_);
}

void TumTrajectoryWriter::append(const TimedPose& p) {
  print_pose(file_, p);
  check();
}

void TumTrajectoryWriter::check() {
  // Flushed line by line: a process killed at any moment leaves every finished frame's line.
  if (std::fflush(file_) != 0 || std::ferror(file_)) throw InputError(path_ + ": write error (" + std::strerror(errno) + ")");
}

void write_tum_trajectory(const std::string& path, const Trajectory& traj) {
  FileCloser file;
  file.f = std::fopen(path.c_str(), "w");
  if (!file.f) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  std::fputs(kHeader, file.f);
  for (const TimedPose& p : traj) print_pose(file.f, p);
  std::FILE* f = file.f;
  file.f = nullptr;
  if (std::ferror(f) || std::fclose(f) != 0) {
    throw InputError(path + ": write error (" + std::strerror(errno) + ")");
  }
}

}  // namespace hf::io
