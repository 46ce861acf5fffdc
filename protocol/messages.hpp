#pragma once
// The messages of the solver-daemon protocol, one struct each, and their payload encoding
// (docs/protocol.md). Decoders check every length against what is left of the payload.
#include <cstdint>
#include <string>
#include <vector>

#include "protocol/frame.hpp"
#include "shared/rigid_transform.hpp"

namespace towtank::protocol {

// Both sides send one first: the daemon checks version and digest, and answers with its own.
struct Hello {
  std::uint16_t protocol_version = kProtocolVersion;
  std::string role;              // "solver" or "daemon"
  std::uint64_t assembly_digest = 0;  // of the assembly file and its grids (assembly_digest())
  std::string carrier;           // "file" or "shm": how the DCI travels
};

struct ObjectPlacement {
  std::string object;
  RigidTransform local;  // relative to the object's parent, as ObjectHierarchy::set_local
};

struct Motion {
  std::int64_t step = 0, iteration = 0;
  double time = 0;
  std::vector<ObjectPlacement> objects;  // objects not listed keep their last placement
  bool conform_free_surface = false;
  std::string level_set;  // where the level set is, when conforming (a carrier location)
};

struct Ready {
  std::uint64_t answered = 0;  // the sequence number of the MOTION answered
  std::string dci;             // where the DCI is (a carrier location)
  std::uint64_t receptors = 0, holes = 0, orphans = 0;
  double seconds = 0;          // spent assembling
};

enum class ErrorCode : std::uint32_t { BadMessage = 1, DigestMismatch = 2, UnknownObject = 3, AssemblyFailed = 4, Orphans = 5 };

struct ErrorMessage {
  ErrorCode code = ErrorCode::BadMessage;
  std::string text;
};

std::vector<std::uint8_t> encode(const Hello& m);
std::vector<std::uint8_t> encode(const Motion& m);
std::vector<std::uint8_t> encode(const Ready& m);
std::vector<std::uint8_t> encode(const ErrorMessage& m);

Hello decode_hello(const Frame& f);
Motion decode_motion(const Frame& f);
Ready decode_ready(const Frame& f);
ErrorMessage decode_error(const Frame& f);
// Decodes the payload of a frame of any type, only to check it (fuzzing, tests).
void decode_any(const Frame& f);

}  // namespace towtank::protocol
