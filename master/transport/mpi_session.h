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

// How long a wait may take before the job is ended as hung (0: no limit), and what it waits
// for, for the message that ends it.
struct MpiWait {
  double seconds = 0.0;
  const char* what = "the other ranks";
};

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
  void broadcast(std::vector<std::byte>& bytes, bool compress = false, std::size_t chunk = std::size_t(32) << 20, const MpiWait& wait = {}) const;
  // The same, but every rank gets a view of the bytes, valid until the next broadcast: on one
  // machine the shared window itself (rank 0 copies in once, nobody copies out), else a buffer
  // this session keeps. What a renderer deserializes the scene from.
  // `first` bounds the wait for the transfer to begin (the master may still be building what
  // it sends), `wait` every wait after it.
  std::span<const std::byte> broadcast_view(const std::vector<std::byte>& bytes_on_rank0, bool compress = false, const MpiWait& first = {},
                                            const MpiWait& wait = {}) const;
  void broadcast_raw(void* data, std::size_t size, const MpiWait& wait = {}) const;  // a fixed-size block, no header
  void barrier(const MpiWait& wait = {}) const;
  // The barrier before every swap, with a watchdog: every renderer checks in with rank 0,
  // which ends the job naming each rank (and its node) that has not arrived within
  // `wait.seconds`; a renderer that hears nothing back from rank 0 within twice that (plus a
  // second) ends it naming the master.
  void frame_barrier(std::uint64_t frame, const MpiWait& wait) const;
  // The node (host) a rank runs on.
  const std::string& node_of(int rank) const { return nodes_[std::size_t(rank)]; }
  // Ends the job: this rank waited `wait.seconds` for `wait.what` in vain.
  [[noreturn]] void end_hung(const MpiWait& wait) const;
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
  std::span<const std::byte> share_on_machine(const std::byte* data, std::size_t size, const MpiWait& wait) const;
  mutable std::vector<std::byte> inbox_;  // broadcast_view's buffer across machines
  std::vector<std::string> nodes_;        // every rank's host name
  int rank_ = 0, size_ = 1;
  bool one_machine_ = false;  // every rank on rank 0's machine
  struct SharedWindow;
  std::unique_ptr<SharedWindow> window_;
};

// The flowcave build and format identity ranks compare at start.
std::string flowcave_identity();

}  // namespace fc
