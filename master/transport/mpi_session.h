#pragma once
// MPI for walls that span machines (DESIGN.md "Two transports, one interface"): rank 0 is the
// master, every other rank a renderer. Waits for the next message or barrier test and sleep
// with a short backoff, so a renderer waiting for the next frame or scene does not burn a core
// polling; a transfer that has begun runs blocking, at full speed.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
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

  // Broadcasts from rank 0; on the others `bytes` is replaced. When every rank shares rank 0's
  // machine, large payloads go through one shared-memory window (one copy in, one copy out per
  // rank); otherwise in chunks of MPI_Bcast, with `compress` each LZ4-compressed first.
  void broadcast(std::vector<std::byte>& bytes, bool compress = false, std::size_t chunk = std::size_t(32) << 20) const;
  // The same, but every rank gets a view of the bytes, valid until the next broadcast: on one
  // machine the shared window itself (rank 0 copies in once, nobody copies out), else a buffer
  // this session keeps. What a renderer deserializes the scene from.
  std::span<const std::byte> broadcast_view(const std::vector<std::byte>& bytes_on_rank0, bool compress = false) const;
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


 private:
  MpiSession() = default;
  // Rank 0's bytes into the machine's shared window; returns the window's view of them.
  std::span<const std::byte> share_on_machine(const std::byte* data, std::size_t size) const;
  mutable std::vector<std::byte> inbox_;  // broadcast_view's buffer across machines
  int rank_ = 0, size_ = 1;
  bool one_machine_ = false;  // every rank on rank 0's machine
  struct SharedWindow;
  std::unique_ptr<SharedWindow> window_;
};

// The flowcave build and format identity ranks compare at start.
std::string flowcave_identity();

}  // namespace fc
