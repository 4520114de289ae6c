// The state file (.drpk): a damaged file is refused with a message that says so, never read as
// different numbers or as a huge allocation; the same state always gives the same bytes.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "drpack/core/error.hpp"
#include "drpack/io/checkpoint.hpp"
#include "support/builders.hpp"
#include "support/scratch.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// The padding bytes after ContactParams::no_tension hold whatever was in memory before. Fill
// those of the stored laws with garbage on purpose, so that a writer that copies them is caught every
// time, not by chance. (The law itself is not const: only its accessor is.)
// The padding after the two one-byte fields (no_tension, model), before the next double.
void dirty_padding(const ContactParams& p) {
  constexpr std::size_t from = offsetof(ContactParams, model) + sizeof(ContactModel);
  constexpr std::size_t to = offsetof(ContactParams, effective_youngs_modulus);
  static_assert(to > from, "ContactParams has no padding left to test");
  static_assert(offsetof(ContactParams, model) == offsetof(ContactParams, no_tension) + sizeof(bool));
  auto* bytes = reinterpret_cast<unsigned char*>(&const_cast<ContactParams&>(p));
  std::memset(bytes + from, 0xA5, to - from);
}

void dirty_padding(Checkpoint& c) {
  for (const Wall& w : c.specimen.walls) dirty_padding(w.law.params());
  dirty_padding(c.specimen.particle_law.params());
}

// Two layers of spheres overlapping by 5 um, on the floor of a box, sliding past each other (y) for
// a few steps: both kinds of contact history exist, stored into the specimen the file holds.
Checkpoint sample_state() {
  SpecimenState s = test::table1_box(0.02, 0.02, 0.05, 0.5);
  OwnEngine engine;
  for (int i = 0; i < 12; ++i)
    s.particles.add({0.0015 + 0.002995 * (i % 6), 0.01, 0.001495 + 0.002995 * (i / 6)}, 1.5e-3, test::density,
                    {0.0, 0.01 * i, 0.0});
  set_time_step(s, 1e-6, DashpotTiming::centred);
  engine.advance(s, 5);
  engine.store_history(s);
  return {"test", "hash", true, 2.5, s, {{1.0, 2.0}, {{"t", "n"}, {{0.5, 0.25}, {1.0, 0.5}}}}};
}

// FNV-1a 64 of everything before the last 8 bytes: the state file's checksum, restated here so
// that a test can craft a file that passes it.
void reseal(std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (std::size_t i = 0; i + 8 < bytes.size(); ++i)
    h = (h ^ static_cast<unsigned char>(bytes[i])) * 1099511628211ULL;
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
}

// Where the position array's length is: after the magic, two strings, the flag and a double.
std::size_t position_length_offset(const Checkpoint& c) {
  return 8 + (8 + c.stage.size()) + (8 + c.inputs_hash.size()) + 1 + 8;
}

void expect_damaged(const std::string& path, const std::string& what) {
  try {
    read_checkpoint(path);
    ADD_FAILURE() << what << ": read without complaint";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << what << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << what << ": " << e.what();
  }
}

TEST(StateFile, IntactFileReadsBackBitwise) {
  omp_set_num_threads(1);
  const Checkpoint c = sample_state();
  const std::string path = test::scratch_path("state-test", "intact.drpk");
  write_checkpoint(path, c);
  const Checkpoint back = read_checkpoint(path);
  EXPECT_EQ(back.stage, c.stage);
  EXPECT_TRUE(back.finished);
  EXPECT_EQ(back.specimen.particles.position, c.specimen.particles.position);
  EXPECT_EQ(back.specimen.particles.velocity, c.specimen.particles.velocity);
  EXPECT_EQ(back.specimen.particles.radius, c.specimen.particles.radius);
  EXPECT_EQ(back.specimen.time, c.specimen.time);
  EXPECT_EQ(back.stage_state.series.rows, c.stage_state.series.rows);
  ASSERT_GT(c.specimen.contacts.pairs.size(), 0u);
  ASSERT_GT(c.specimen.contacts.walls.size(), 0u);
  ASSERT_EQ(back.specimen.contacts.pairs.size(), c.specimen.contacts.pairs.size());
  EXPECT_EQ(back.specimen.contacts.pairs[0].spring, c.specimen.contacts.pairs[0].spring);
  EXPECT_EQ(back.specimen.contacts.walls.size(), c.specimen.contacts.walls.size());
}

// Hertz-Mindlin with rolling resistance: the law and the rolling moments come back, and the run
// continues from the file bitwise as it would have without it.
TEST(StateFile, RollingMomentsAndTheLawContinueBitwise) {
  omp_set_num_threads(1);
  Checkpoint c = sample_state();
  OwnEngine engine;  // goes on from the history sample_state stored; `back` gets an engine of its own
  ContactParams p = c.specimen.particle_law.params();
  p.model = ContactModel::hertz_mindlin;
  p.effective_youngs_modulus = 5e7;
  p.effective_shear_modulus = 2e7;
  p.restitution = 0.4;
  p.rolling_friction = 0.1;
  p.rolling_damping = 0.3;
  c.specimen.particle_law = ContactLaw(p);
  for (auto& v : c.specimen.particles.angular_velocity) v = {1.0, 2.0, 0.5};
  engine.advance(c.specimen, 20);
  engine.store_history(c.specimen);
  const std::string path = test::scratch_path("state-test", "rolling.drpk");
  write_checkpoint(path, c);
  Checkpoint back = read_checkpoint(path);
  EXPECT_EQ(back.specimen.particle_law.params().model, ContactModel::hertz_mindlin);
  EXPECT_EQ(back.specimen.particle_law.params().rolling_friction, 0.1);
  bool rolls = false;
  for (const auto& h : c.specimen.contacts.pairs) rolls = rolls || h.rolling != Vec3{};
  EXPECT_TRUE(rolls);
  OwnEngine resumed;
  engine.advance(c.specimen, 50);
  resumed.advance(back.specimen, 50);
  EXPECT_EQ(back.specimen.particles.position, c.specimen.particles.position);
  EXPECT_EQ(back.specimen.particles.angular_velocity, c.specimen.particles.angular_velocity);
}

TEST(StateFile, AnyFlippedByteIsRefusedAsDamaged) {
  omp_set_num_threads(1);
  const std::string path = test::scratch_path("state-test", "flipped.drpk");
  write_checkpoint(path, sample_state());
  const std::string good = read_bytes(path);
  ASSERT_GT(good.size(), 200u);
  // The stage name's length, the header's flag, a position, the middle, the last byte of the data
  // and the checksum itself.
  for (std::size_t at : {std::size_t{8}, std::size_t{8 + 8 + 4 + 8 + 4}, std::size_t{100}, good.size() / 2,
                         good.size() - 9, good.size() - 1}) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    write_bytes(path, bad);
    expect_damaged(path, "byte " + std::to_string(at));
  }
}

TEST(StateFile, TruncatedFileIsRefused) {
  omp_set_num_threads(1);
  const std::string path = test::scratch_path("state-test", "truncated.drpk");
  write_checkpoint(path, sample_state());
  const std::string good = read_bytes(path);
  const std::size_t size = good.size();
  for (std::size_t keep : {size - 1, size - 8, size / 2, std::size_t{20}, std::size_t{12}}) {
    write_bytes(path, good.substr(0, keep));
    expect_damaged(path, "first " + std::to_string(keep) + " bytes");
  }
  for (std::size_t keep : {std::size_t{0}, std::size_t{7}}) {  // not even the magic
    write_bytes(path, good.substr(0, keep));
    EXPECT_THROW(read_checkpoint(path), Error) << keep;
  }
}

TEST(StateFile, FileOfThePreviousVersionIsRefused) {
  omp_set_num_threads(1);
  const std::string path = test::scratch_path("state-test", "old.drpk");
  write_checkpoint(path, sample_state());
  std::string old = read_bytes(path);
  old[7] = '2';  // DRPACKC2: no checksum, raw structs
  write_bytes(path, old);
  try {
    read_checkpoint(path);
    ADD_FAILURE() << "an old file was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another drpack version"), std::string::npos) << e.what();
  }
}

TEST(StateFile, ArrayLengthBeyondTheFileIsAnErrorNotAnAllocation) {
  omp_set_num_threads(1);
  const Checkpoint c = sample_state();
  const std::string path = test::scratch_path("state-test", "long.drpk");
  write_checkpoint(path, c);
  const std::string good = read_bytes(path);
  const std::size_t at = position_length_offset(c);
  std::uint64_t n;
  std::memcpy(&n, good.data() + at, 8);
  ASSERT_EQ(n, c.specimen.particles.size());
  // Implausible (24 TB), large enough to be allocated and fail late (15 GB), and merely one element
  // more than the file holds.
  const std::uint64_t one_more = good.size() / sizeof(Vec3);
  for (std::uint64_t len : {std::uint64_t{1} << 40, std::uint64_t{600} << 20, one_more}) {
    std::string bad = good;
    std::memcpy(bad.data() + at, &len, 8);
    reseal(bad);
    write_bytes(path, bad);
    try {
      read_checkpoint(path);
      ADD_FAILURE() << len << ": read without complaint";
    } catch (const Error& e) {
      const std::string expected = "damaged file: array length " + std::to_string(len) + " exceeds the file";
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

TEST(StateFile, StringLengthBeyondTheFileIsAnError) {
  omp_set_num_threads(1);
  const std::string path = test::scratch_path("state-test", "string.drpk");
  write_checkpoint(path, sample_state());
  std::string bad = read_bytes(path);
  const std::uint64_t len = std::uint64_t{1} << 50;
  std::memcpy(bad.data() + 8, &len, 8);  // the stage name's length
  reseal(bad);
  write_bytes(path, bad);
  expect_damaged(path, "stage name length");
}

TEST(StateFile, SameStateGivesTheSameBytes) {
  omp_set_num_threads(1);
  const std::string a = test::scratch_path("state-test", "a.drpk"),
                    b = test::scratch_path("state-test", "b.drpk");
  write_checkpoint(a, sample_state());
  Checkpoint dirty = sample_state();
  dirty_padding(dirty);
  write_checkpoint(b, dirty);
  const std::string bytes_a = read_bytes(a), bytes_b = read_bytes(b);
  ASSERT_EQ(bytes_a.size(), bytes_b.size());
  EXPECT_TRUE(bytes_a == bytes_b) << "two writes of the same state differ";
}

TEST(StateFile, WriteReadWriteGivesTheSameBytes) {
  omp_set_num_threads(1);
  const std::string a = test::scratch_path("state-test", "first.drpk"),
                    b = test::scratch_path("state-test", "second.drpk");
  Checkpoint dirty = sample_state();
  dirty_padding(dirty);
  write_checkpoint(a, dirty);
  write_checkpoint(b, read_checkpoint(a));
  EXPECT_TRUE(read_bytes(a) == read_bytes(b)) << "a state read back and written again differs";
}

// A state sent to another MPI rank (the sweep in groups of ranks) is the file's bytes in memory:
// the same bytes, read back bitwise, and refused by the same checks.
TEST(StateFile, TheBytesInMemoryAreTheFilesAndReadBackTheSame) {
  omp_set_num_threads(1);
  const std::string path = test::scratch_path("state-test", "memory.drpk");
  const Checkpoint c = sample_state();
  write_checkpoint(path, c);
  const std::string bytes = checkpoint_bytes(c);
  EXPECT_TRUE(bytes == read_bytes(path));
  EXPECT_TRUE(checkpoint_bytes(checkpoint_of_bytes(bytes, "sent")) == bytes);
  std::string damaged = bytes;
  damaged[damaged.size() / 2] ^= 0x01;
  try {
    checkpoint_of_bytes(damaged, "rank 1's reply");
    ADD_FAILURE() << "a damaged state was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rank 1's reply");
  }
}

}  // namespace
}  // namespace drpack
