#pragma once
// MPI for walls that span machines (DESIGN.md "Two transports, one interface"): rank 0 is the
// master, every other rank a renderer. Waits for the next message or barrier test and sleep
// with a short backoff, so a renderer waiting for the next frame or scene does not burn a core
// polling; a transfer that has begun runs blocking, at full speed.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fc {

class MpiSession {
 public:
  // Starts MPI when this process was launched by mpirun with more than one rank (else null).
  // Threads: only one calls MPI at a time (MPI_THREAD_SERIALIZED).
  static std::unique_ptr<MpiSession> start_if_launched();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Broadcasts from rank 0; on the others `bytes` is replaced. Large payloads go in chunks;
  // with `compress` each chunk is LZ4-compressed first (the header says so).
  void broadcast(std::vector<std::byte>& bytes, bool compress = false, std::size_t chunk = std::size_t(32) << 20) const;
  void broadcast_raw(void* data, std::size_t size) const;  // a fixed-size block, no header
  void barrier() const;
  // Every rank's text gathered on rank 0 (empty elsewhere).
  std::vector<std::string> gather(const std::string& text) const;
  // Ends every rank (MPI_Abort) after printing `why`.
  [[noreturn]] void abort(const std::string& why) const;

  // Ranks that started with a different flowcave build or scene format refuse to go on: each
  // rank's identity is compared with rank 0's; a mismatch names the rank and both identities,
  // and aborts the job.
  void check_same_build(const std::string& identity) const;

  // How long collectives waited, in total, and how often they slept (for the idle-CPU check).
  std::chrono::nanoseconds waited() const { return waited_; }

 private:
  MpiSession() = default;
  int rank_ = 0, size_ = 1;
  mutable std::chrono::nanoseconds waited_{0};
};

// The flowcave build and format identity ranks compare at start.
std::string flowcave_identity();

}  // namespace fc
