// Relay boards through the scripted transport: the protocol, checks after every command,
// unplug and replug, several boards, the faults a technician meets.
#include <gtest/gtest.h>

#include "fake_relay_transport.h"
#include "vigil/core/error.h"
#include "vigil/hw/usb/usb_relay_lights.h"

namespace vigil::hw {
namespace {

using test::FakeRelayTransport;

TEST(RelayBoard, ProductNamesGiveTheRelayCount) {
  EXPECT_EQ(RelayBoard::relayCountFromProduct("USBRelay2"), 2);
  EXPECT_EQ(RelayBoard::relayCountFromProduct("USBRelay8"), 8);
  EXPECT_EQ(RelayBoard::relayCountFromProduct("USBRelay9"), 0);
  EXPECT_EQ(RelayBoard::relayCountFromProduct("USBRelayX"), 0);
  EXPECT_EQ(RelayBoard::relayCountFromProduct("Keyboard"), 0);
}

TEST(UsbRelayLights, SwitchesAndReadsBack) {
  auto t = std::make_shared<FakeRelayTransport>();
  auto board = t->add("ABCDE", 2, "1-2");
  UsbRelayLights lights(t);
  EXPECT_EQ(lights.lightCount(), 2);
  lights.set(2, true);
  EXPECT_EQ(board->state, 0b10);
  EXPECT_EQ(lights.states(), (std::vector<bool>{false, true}));
  lights.set(1, true);
  lights.set(2, false);
  EXPECT_EQ(board->state, 0b01);
  lights.allOff();
  EXPECT_EQ(board->state, 0);
  EXPECT_NE(lights.name().find("ABCDE"), std::string::npos);
}

TEST(UsbRelayLights, ARelayThatDoesNotFollowIsAnError) {
  auto t = std::make_shared<FakeRelayTransport>();
  auto board = t->add("ABCDE", 2, "1-2");
  board->stuckRelay = 1;
  UsbRelayLights lights(t);
  try {
    lights.set(1, true);
    FAIL() << "a stuck relay must be reported";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("did not switch on"), std::string::npos);
  }
  lights.set(2, true);  // the other relay still works
  EXPECT_EQ(board->state, 0b10);
}

TEST(UsbRelayLights, RelayBeyondTheBoardIsBadInput) {
  auto t = std::make_shared<FakeRelayTransport>();
  t->add("ABCDE", 2, "1-2");
  UsbRelayLights lights(t);
  EXPECT_THROW(lights.set(3, true), InputError);
  EXPECT_THROW(lights.set(0, true), InputError);
}

TEST(UsbRelayLights, UnplugMidSequenceIsReportedAndReplugFindsTheBoard) {
  auto t = std::make_shared<FakeRelayTransport>();
  auto board = t->add("ABCDE", 2, "1-2");
  UsbRelayLights lights(t);
  lights.set(1, true);
  board->unplugAfter = 0;
  EXPECT_THROW(lights.set(1, false), DeviceUnplugged);
  EXPECT_THROW(lights.set(2, true), DeviceUnplugged) << "still gone";
  // Unpowered relays are off; plugged into another socket, found again by serial.
  board->plugged = true;
  board->unplugAfter = -1;
  board->state = 0;
  board->location = "1-4";
  lights.set(2, true);
  EXPECT_EQ(board->state, 0b10);
}

// Found by fuzzing: another board model with the same serial was taken for the one that
// went away, and states() then listed its 8 relays for the 2 lights.
TEST(UsbRelayLights, AReplugWithAnotherRelayCountIsNotTheSameBoard) {
  auto t = std::make_shared<FakeRelayTransport>();
  auto board = t->add("ABCDE", 2, "1-2");
  UsbRelayLights lights(t);
  board->unplugAfter = 0;
  EXPECT_THROW(lights.set(1, true), DeviceUnplugged);
  board->plugged = false;
  t->add("ABCDE", 8, "1-3");
  try {
    lights.set(1, true);
    FAIL() << "a different board was used";
  } catch (const DeviceUnplugged& e) {
    EXPECT_NE(std::string(e.what()).find("8 relays instead of 2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(lights.states().size(), 2u);
  EXPECT_EQ(lights.lightCount(), 2);
}

TEST(UsbRelayLights, SeveralBoardsBySerial) {
  auto t = std::make_shared<FakeRelayTransport>();
  auto b = t->add("BBBBB", 2, "1-3");
  auto a = t->add("AAAAA", 4, "1-2");
  UsbRelayLights all(t);
  EXPECT_EQ(all.lightCount(), 6);
  all.set(5, true);  // boards in serial order: AAAAA relays 1-4, then BBBBB 1-2
  EXPECT_EQ(b->state, 0b01);
  all.allOff();
  UsbRelayLights onlyB(t, std::string("BBBBB"));
  EXPECT_EQ(onlyB.lightCount(), 2);
  onlyB.set(2, true);
  EXPECT_EQ(b->state, 0b10);
  EXPECT_EQ(a->state, 0);
  EXPECT_THROW(UsbRelayLights(t, std::string("ZZZZZ")), DeviceError);
}

TEST(UsbRelayLights, DuplicateSerialsAndNoBoardAreClearErrors) {
  auto none = std::make_shared<FakeRelayTransport>();
  try {
    UsbRelayLights lights(none);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("no relay board found"), std::string::npos);
  }
  auto twins = std::make_shared<FakeRelayTransport>();
  twins->add("SAME1", 2, "1-2");
  twins->add("SAME1", 2, "1-3");
  try {
    UsbRelayLights lights(twins);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("two relay boards report serial"), std::string::npos) << e.what();
  }
}

TEST(UsbRelayLights, DestructorSwitchesEverythingOff) {
  auto t = std::make_shared<FakeRelayTransport>();
  auto board = t->add("ABCDE", 2, "1-2");
  {
    UsbRelayLights lights(t);
    lights.set(1, true);
    lights.set(2, true);
  }
  EXPECT_EQ(board->state, 0);
}

TEST(RelayBoards, ListingReportsBoardsAndProblems) {
  FakeRelayTransport t;
  t.add("AAAAA", 2, "1-2");
  auto gone = t.add("BBBBB", 2, "1-3");
  gone->unplugAfter = 0;
  std::vector<std::string> problems;
  const auto boards = listRelayBoards(t, &problems);
  ASSERT_EQ(boards.size(), 1u);
  EXPECT_EQ(boards[0].serial, "AAAAA");
  EXPECT_EQ(boards[0].relays, 2);
  EXPECT_EQ(problems.size(), 1u);
}

}  // namespace
}  // namespace vigil::hw
