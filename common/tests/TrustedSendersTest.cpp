// dds::TrustedSenders (issue #14, docs/security.md §2): open until bound, then only the bound
// participants' writers are admitted; a refused participant is reported once.
#include <gtest/gtest.h>

#include "common/dds/TrustedSenders.hpp"

namespace railcosim::dds {
namespace {

using dds::TrustedSenders;

TrustedSenders::Guid writerOf(unsigned char participant, unsigned char entity) {
  TrustedSenders::Guid g;
  for (auto& b : g.guidPrefix.value) b = participant;
  g.entityId.value[3] = entity;
  return g;
}

TEST(TrustedSenders, AdmitsEveryoneUntilBoundThenOnlyTheBoundParticipants) {
  TrustedSenders t;
  EXPECT_FALSE(t.bound());
  EXPECT_TRUE(t.admits(writerOf(7, 1)));
  t.bind({writerOf(1, 0).guidPrefix, writerOf(2, 0).guidPrefix});
  EXPECT_TRUE(t.bound());
  // Any writer of a bound participant (the control writer and the case writer of one coupler).
  EXPECT_TRUE(t.admits(writerOf(1, 3)));
  EXPECT_TRUE(t.admits(writerOf(1, 9)));
  EXPECT_TRUE(t.admits(writerOf(2, 4)));
  EXPECT_FALSE(t.admits(writerOf(7, 1)));
  EXPECT_FALSE(t.admits(TrustedSenders::Guid::unknown()));
}

TEST(TrustedSenders, ReportsARefusedParticipantOncePerTopicWhateverItsWriter) {
  TrustedSenders t;
  t.bind({writerOf(1, 0).guidPrefix});
  EXPECT_TRUE(t.firstRefusal(writerOf(7, 1), "railcosim/control"));
  EXPECT_FALSE(t.firstRefusal(writerOf(7, 2), "railcosim/control"));
  EXPECT_TRUE(t.firstRefusal(writerOf(7, 2), "railcosim/loads/applied"));
  EXPECT_TRUE(t.firstRefusal(writerOf(8, 1), "railcosim/control"));
}

}  // namespace
}  // namespace railcosim::dds
