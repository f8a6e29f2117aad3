#include "daemon/recorder.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "kb/csv.h"
#include "kb/value_text.h"

namespace flotilla::daemon {

Status Recorder::open(const std::string& dir, std::unique_ptr<Recorder>& out) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
    return Status::error("record.dir: cannot create " + dir + ": " + std::strerror(errno));
  }
  std::unique_ptr<Recorder> r(new Recorder());
  r->poses_ = std::fopen((dir + "/poses.csv").c_str(), "w");
  r->deltas_ = std::fopen((dir + "/deltas.csv").c_str(), "w");
  if (r->poses_ == nullptr || r->deltas_ == nullptr) {
    return Status::error("record.dir: cannot write in " + dir + ": " + std::strerror(errno));
  }
  std::fputs("t_s,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps\n", r->poses_);
  std::fputs("t_s,direction,key,clock,writer,value\n", r->deltas_);
  out = std::move(r);
  return Status();
}

Recorder::~Recorder() {
  if (poses_ != nullptr) std::fclose(poses_);
  if (deltas_ != nullptr) std::fclose(deltas_);
}

void Recorder::pose(double t_s, const std::optional<hal::Pose>& truth, const hal::Pose& e) {
  if (truth) {
    std::fprintf(poses_, "%.3f,%.4f,%.4f,%.5f,", t_s, truth->position.x(), truth->position.y(),
                 truth->heading_rad);
  } else {
    std::fprintf(poses_, "%.3f,,,,", t_s);
  }
  std::fprintf(poses_, "%.4f,%.4f,%.5f,%.4f\n", e.position.x(), e.position.y(), e.heading_rad, e.speed_mps);
}

void Recorder::delta(double t_s, kb::GossipTransport::RecordEvent event, const kb::Record& record) {
  using E = kb::GossipTransport::RecordEvent;
  const char* direction = event == E::kSent ? "sent" : event == E::kApplied ? "applied" : "stale";
  const std::string value = csv_cell(kb::format_value(record.value));
  std::lock_guard<std::mutex> guard(deltas_mutex_);
  std::fprintf(deltas_, "%.3f,%s,%s,%llu,%llu,%s\n", t_s, direction, csv_cell(record.key).c_str(),
               static_cast<unsigned long long>(record.version.clock),
               static_cast<unsigned long long>(record.version.writer), value.c_str());
}

void Recorder::flush() {
  std::fflush(poses_);
  std::lock_guard<std::mutex> guard(deltas_mutex_);
  std::fflush(deltas_);
}

}  // namespace flotilla::daemon
