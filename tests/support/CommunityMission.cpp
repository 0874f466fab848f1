#include "CommunityMission.h"

#include <cstdio>

namespace moos::test {

CommunityMission::CommunityMission(const std::string& community, const std::string& blocks)
    : db_({}, "Community = " + community + "\n") {
  path_ = writeTempFile("ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db_.port()) +
                            "\nCommunity = " + community + "\nTERM_REPORTING = false\n" + blocks,
                        ".moos");
}

CommunityMission::~CommunityMission() { std::remove(path_.c_str()); }

}  // namespace moos::test
