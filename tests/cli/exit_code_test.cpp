#include "cli/exit_code.hpp"

#include <gtest/gtest.h>

namespace hamr::cli {
namespace {

TEST(ExitCodeTest, HttpStatusesMapToTheDocumentedCodes) {
  EXPECT_EQ(exit_code_for_status(200), ExitCode::Ok);
  EXPECT_EQ(exit_code_for_status(201), ExitCode::Ok);
  EXPECT_EQ(exit_code_for_status(202), ExitCode::Ok);
  EXPECT_EQ(exit_code_for_status(404), ExitCode::NotFound);
  EXPECT_EQ(exit_code_for_status(400), ExitCode::Refused);
  EXPECT_EQ(exit_code_for_status(409), ExitCode::Refused);
  EXPECT_EQ(exit_code_for_status(413), ExitCode::Refused);
  EXPECT_EQ(exit_code_for_status(401), ExitCode::Auth);
  EXPECT_EQ(exit_code_for_status(403), ExitCode::Auth);
  EXPECT_EQ(exit_code_for_status(500), ExitCode::ServerError);
  EXPECT_EQ(exit_code_for_status(503), ExitCode::ServerError);
  EXPECT_EQ(exit_code_for_status(405), ExitCode::Other);
  EXPECT_EQ(exit_code_for_status(302), ExitCode::Other);
}

TEST(ExitCodeTest, CodesHaveTheirDocumentedNumbers) {
  EXPECT_EQ(static_cast<int>(ExitCode::Ok), 0);
  EXPECT_EQ(static_cast<int>(ExitCode::Other), 1);
  EXPECT_EQ(static_cast<int>(ExitCode::Usage), 2);
  EXPECT_EQ(static_cast<int>(ExitCode::NotFound), 3);
  EXPECT_EQ(static_cast<int>(ExitCode::Refused), 4);
  EXPECT_EQ(static_cast<int>(ExitCode::Auth), 5);
  EXPECT_EQ(static_cast<int>(ExitCode::Unreachable), 6);
  EXPECT_EQ(static_cast<int>(ExitCode::ServerError), 7);
}

TEST(ExitCodeTest, TransportFailuresAreUnreachableUnlessTheHandshakeWasAnswered) {
  using Kind = net::TransportError::Kind;
  for (const auto kind : {Kind::Resolve, Kind::Connect, Kind::Timeout, Kind::Io}) {
    EXPECT_EQ(exit_code_for(net::TransportError{kind, "x", {}}), ExitCode::Unreachable);
  }
  EXPECT_EQ(exit_code_for(net::TransportError{Kind::Declined, "x", net::ApiResponse{401, "", ""}}),
            ExitCode::Auth);
  EXPECT_EQ(exit_code_for(net::TransportError{Kind::Declined, "x", net::ApiResponse{404, "", ""}}),
            ExitCode::NotFound);
  EXPECT_EQ(exit_code_for(net::TransportError{Kind::Declined, "x", net::ApiResponse{200, "", ""}}),
            ExitCode::Other);
}

TEST(ExitCodeTest, HelpListsEveryCode) {
  const std::string help(exit_code_help());
  for (const char* line : {"  0  ok", "  1  ", "  2  usage", "  3  not found", "  4  refused",
                           "  5  auth", "  6  cannot connect", "  7  server error"}) {
    EXPECT_NE(help.find(line), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace hamr::cli
