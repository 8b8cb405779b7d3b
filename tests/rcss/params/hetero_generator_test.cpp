#include "rcss/params/hetero_generator.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace hamr::rcss::params {
namespace {

constexpr int kSeed = 1797289217;

// Types 1…17 for kSeed and default parameters, as printed for a v14 client
// by rcssserver 19.0.0's own HeteroPlayer (src/heteroplayer.cpp built
// against stub parameter classes holding the defaults, g++ 12/libstdc++).
// Types 2, 3, 8, 15 and 16 needed more than one trial, so the rejection path
// and its draw order are covered.
constexpr std::string_view kRcssserverTypes =
    "(player_type (id 1)(player_speed_max 1.05)(stamina_inc_max 50.7573)"
    "(player_decay 0.475089)(inertia_moment 6.87724)(dash_power_rate 0.00504045)"
    "(player_size 0.3)(kickable_margin 0.710177)(kick_rand 0.110177)(extra_stamina 76.1999)"
    "(effort_max 0.8952)(effort_min 0.4952)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.24751))\n"
    "(player_type (id 2)(player_speed_max 1.05)(stamina_inc_max 41.8484)"
    "(player_decay 0.373988)(inertia_moment 4.34969)(dash_power_rate 0.00652526)"
    "(player_size 0.3)(kickable_margin 0.636051)(kick_rand 0.0360512)(extra_stamina 96.8671)"
    "(effort_max 0.812532)(effort_min 0.412532)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.15851))\n"
    "(player_type (id 3)(player_speed_max 1.05)(stamina_inc_max 43.267)"
    "(player_decay 0.351314)(inertia_moment 3.78285)(dash_power_rate 0.00628884)"
    "(player_size 0.3)(kickable_margin 0.734357)(kick_rand 0.134357)(extra_stamina 81.6856)"
    "(effort_max 0.873258)(effort_min 0.473258)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.15788))\n"
    "(player_type (id 4)(player_speed_max 1.05)(stamina_inc_max 41.3998)"
    "(player_decay 0.357066)(inertia_moment 3.92664)(dash_power_rate 0.00660003)"
    "(player_size 0.3)(kickable_margin 0.676966)(kick_rand 0.0769662)(extra_stamina 50.3313)"
    "(effort_max 0.998675)(effort_min 0.598675)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.10574))\n"
    "(player_type (id 5)(player_speed_max 1.05)(stamina_inc_max 48.1807)"
    "(player_decay 0.397897)(inertia_moment 4.94742)(dash_power_rate 0.00546989)"
    "(player_size 0.3)(kickable_margin 0.749864)(kick_rand 0.149864)(extra_stamina 61.1757)"
    "(effort_max 0.955297)(effort_min 0.555297)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.12669))\n"
    "(player_type (id 6)(player_speed_max 1.05)(stamina_inc_max 43.7506)"
    "(player_decay 0.392943)(inertia_moment 4.82358)(dash_power_rate 0.00620823)"
    "(player_size 0.3)(kickable_margin 0.694785)(kick_rand 0.0947847)(extra_stamina 62.4944)"
    "(effort_max 0.950022)(effort_min 0.550022)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.06989))\n"
    "(player_type (id 7)(player_speed_max 1.05)(stamina_inc_max 51.4927)"
    "(player_decay 0.427549)(inertia_moment 5.68872)(dash_power_rate 0.00491788)"
    "(player_size 0.3)(kickable_margin 0.744178)(kick_rand 0.144178)(extra_stamina 79.0917)"
    "(effort_max 0.883633)(effort_min 0.483633)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.12985))\n"
    "(player_type (id 8)(player_speed_max 1.05)(stamina_inc_max 46.431)"
    "(player_decay 0.446845)(inertia_moment 6.17113)(dash_power_rate 0.0057615)"
    "(player_size 0.3)(kickable_margin 0.791934)(kick_rand 0.191934)(extra_stamina 81.9271)"
    "(effort_max 0.872292)(effort_min 0.472292)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.07293))\n"
    "(player_type (id 9)(player_speed_max 1.05)(stamina_inc_max 44.2043)"
    "(player_decay 0.308897)(inertia_moment 2.72241)(dash_power_rate 0.00613261)"
    "(player_size 0.3)(kickable_margin 0.611914)(kick_rand 0.0119135)(extra_stamina 71.3344)"
    "(effort_max 0.914662)(effort_min 0.514662)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.04438))\n"
    "(player_type (id 10)(player_speed_max 1.05)(stamina_inc_max 51.7173)"
    "(player_decay 0.40227)(inertia_moment 5.05675)(dash_power_rate 0.00488045)"
    "(player_size 0.3)(kickable_margin 0.616129)(kick_rand 0.0161293)(extra_stamina 50.282)"
    "(effort_max 0.998872)(effort_min 0.598872)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.10062))\n"
    "(player_type (id 11)(player_speed_max 1.05)(stamina_inc_max 49.156)"
    "(player_decay 0.44557)(inertia_moment 6.13926)(dash_power_rate 0.00530733)"
    "(player_size 0.3)(kickable_margin 0.63629)(kick_rand 0.0362901)(extra_stamina 90.9833)"
    "(effort_max 0.836067)(effort_min 0.436067)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.15173))\n"
    "(player_type (id 12)(player_speed_max 1.05)(stamina_inc_max 41.7046)"
    "(player_decay 0.411185)(inertia_moment 5.27962)(dash_power_rate 0.00654923)"
    "(player_size 0.3)(kickable_margin 0.600437)(kick_rand 0.000436646)"
    "(extra_stamina 75.7446)(effort_max 0.897022)(effort_min 0.497022)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.11058))\n"
    "(player_type (id 13)(player_speed_max 1.05)(stamina_inc_max 45.446)"
    "(player_decay 0.40645)(inertia_moment 5.16125)(dash_power_rate 0.00592566)"
    "(player_size 0.3)(kickable_margin 0.652787)(kick_rand 0.0527869)(extra_stamina 83.9646)"
    "(effort_max 0.864141)(effort_min 0.464141)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.05432))\n"
    "(player_type (id 14)(player_speed_max 1.05)(stamina_inc_max 48.6643)"
    "(player_decay 0.433951)(inertia_moment 5.84876)(dash_power_rate 0.00538928)"
    "(player_size 0.3)(kickable_margin 0.66503)(kick_rand 0.0650302)(extra_stamina 97.8165)"
    "(effort_max 0.808734)(effort_min 0.408734)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.25068))\n"
    "(player_type (id 15)(player_speed_max 1.05)(stamina_inc_max 41.4083)"
    "(player_decay 0.387202)(inertia_moment 4.68005)(dash_power_rate 0.00659861)"
    "(player_size 0.3)(kickable_margin 0.722403)(kick_rand 0.122403)(extra_stamina 89.7041)"
    "(effort_max 0.841183)(effort_min 0.441183)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.18932))\n"
    "(player_type (id 16)(player_speed_max 1.05)(stamina_inc_max 47.4164)"
    "(player_decay 0.316152)(inertia_moment 2.90381)(dash_power_rate 0.00559727)"
    "(player_size 0.3)(kickable_margin 0.682114)(kick_rand 0.0821136)(extra_stamina 65.9755)"
    "(effort_max 0.936098)(effort_min 0.536098)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.19875))\n"
    "(player_type (id 17)(player_speed_max 1.05)(stamina_inc_max 40.6459)"
    "(player_decay 0.388931)(inertia_moment 4.72328)(dash_power_rate 0.00672568)"
    "(player_size 0.3)(kickable_margin 0.649597)(kick_rand 0.0495972)(extra_stamina 63.0915)"
    "(effort_max 0.947634)(effort_min 0.547634)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.11751))\n";


std::string render(const std::vector<PlayerType>& types, int version) {
  std::string out;
  for (std::size_t i = 1; i < types.size(); ++i) {
    out += types[i].to_message(version);
    out += '\n';
  }
  return out;
}

TEST(HeteroGeneratorTest, ReproducesRcssserverTypesForSeed) {
  const auto types = generate_player_types(PlayerParams(), ServerParams(), kSeed);
  ASSERT_EQ(types.size(), 18u);
  EXPECT_EQ(render(types, 14), kRcssserverTypes);
}

TEST(HeteroGeneratorTest, ReproducesRcssserverBitForBit) {
  // Full-precision values of rcssserver's type 1 for kSeed.
  const auto types = generate_player_types(PlayerParams(), ServerParams(), kSeed);
  EXPECT_EQ(types[1].player_decay, 0.47508947040486216);
  EXPECT_EQ(types[1].dash_power_rate, 0.0050404450135708278);
  EXPECT_EQ(types[1].stamina_inc_max, 50.757329918575039);
  EXPECT_EQ(types[1].extra_stamina, 76.199897157612455);
  EXPECT_EQ(types[1].catchable_area_l_stretch, 1.2475144146944022);
}

TEST(HeteroGeneratorTest, TypeZeroIsTheDefaults) {
  ServerParams server;
  server.player_decay = 0.45;
  const auto types = generate_player_types(PlayerParams(), server, kSeed);
  EXPECT_EQ(types[0], PlayerType::from_defaults(server));
  EXPECT_EQ(types[0].id, 0);
  for (std::size_t i = 0; i < types.size(); ++i) {
    EXPECT_EQ(types[i].id, static_cast<int>(i));
  }
}

TEST(HeteroGeneratorTest, EveryTypeSatisfiesTheTradeOffs) {
  const ServerParams server;
  const PlayerParams player;
  for (int seed : {0, 1, 42, 65535, kSeed}) {
    const auto types = generate_player_types(player, server, seed);
    for (std::size_t i = 1; i < types.size(); ++i) {
      const PlayerType& t = types[i];
      SCOPED_TRACE(testing::Message() << "seed " << seed << " type " << i);
      EXPECT_DOUBLE_EQ(t.player_speed_max, 1.05);
      EXPECT_GE(t.player_decay, 0.3);
      EXPECT_LT(t.player_decay, 0.5);
      EXPECT_NEAR(t.inertia_moment, 5.0 + (t.player_decay - 0.4) * 25.0, 1e-9);
      EXPECT_GE(t.dash_power_rate, 0.0048);
      EXPECT_LT(t.dash_power_rate, 0.0068);
      EXPECT_NEAR(t.stamina_inc_max, 45.0 - (t.dash_power_rate - 0.006) * 6000.0, 1e-9);
      EXPECT_GE(t.kickable_margin, 0.6);
      EXPECT_LT(t.kickable_margin, 0.8);
      EXPECT_NEAR(t.kick_rand, 0.1 + (t.kickable_margin - 0.7), 1e-12);
      EXPECT_GE(t.extra_stamina, 50.0);
      EXPECT_LT(t.extra_stamina, 100.0);
      EXPECT_NEAR(t.effort_max, 1.0 - (t.extra_stamina - 50.0) * 0.004, 1e-12);
      EXPECT_NEAR(t.effort_min, 0.6 - (t.extra_stamina - 50.0) * 0.004, 1e-12);
      EXPECT_GE(t.catchable_area_l_stretch, 1.0);
      EXPECT_LT(t.catchable_area_l_stretch, 1.3);
      EXPECT_DOUBLE_EQ(t.kick_power_rate, 0.027);
      EXPECT_DOUBLE_EQ(t.player_size, 0.3);
      const double speed = 100.0 * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
      EXPECT_GT(speed, 0.75 - 1e-10);
      EXPECT_LT(speed, 1.05 + 1e-10);
    }
  }
}

TEST(HeteroGeneratorTest, SameSeedSameTypesDifferentSeedsDiffer) {
  const auto a = generate_player_types(PlayerParams(), ServerParams(), 7);
  const auto b = generate_player_types(PlayerParams(), ServerParams(), 7);
  const auto c = generate_player_types(PlayerParams(), ServerParams(), 8);
  EXPECT_EQ(a, b);
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 1; i < a.size(); ++i) {
    EXPECT_NE(a[i], c[i]) << "type " << i;
  }
}

TEST(HeteroGeneratorTest, FallsBackToDefaultsAfterThousandTrials) {
  ServerParams server;
  server.player_speed_max_min = 2.0;  // no type can reach it
  HeteroGenerator generator(PlayerParams(), server, kSeed);
  PlayerType expected = PlayerType::from_defaults(server);
  expected.id = 5;
  EXPECT_EQ(generator.next(5), expected);
  EXPECT_EQ(generator.last_trials(), HeteroGenerator::kMaxTrials + 1);
}

TEST(HeteroGeneratorTest, FixedRangesDrawNothing) {
  // A range with min == max yields min without touching the engine, so
  // changing a fixed value leaves every drawn value as it was.
  PlayerParams fixed;
  fixed.kick_power_rate_delta_min = 0.01;
  fixed.kick_power_rate_delta_max = 0.01;
  fixed.foul_detect_probability_delta_factor = 2.0;
  const auto base = generate_player_types(PlayerParams(), ServerParams(), kSeed);
  const auto types = generate_player_types(fixed, ServerParams(), kSeed);
  for (std::size_t i = 1; i < types.size(); ++i) {
    EXPECT_DOUBLE_EQ(types[i].kick_power_rate, 0.037);
    EXPECT_DOUBLE_EQ(types[i].foul_detect_probability, 0.52);
    EXPECT_EQ(types[i].player_decay, base[i].player_decay);
    EXPECT_EQ(types[i].catchable_area_l_stretch, base[i].catchable_area_l_stretch);
  }
}

TEST(HeteroGeneratorTest, ReversedRangesAreSwapped) {
  PlayerParams reversed;
  reversed.player_decay_delta_min = 0.1;
  reversed.player_decay_delta_max = -0.1;
  EXPECT_EQ(generate_player_types(reversed, ServerParams(), kSeed),
            generate_player_types(PlayerParams(), ServerParams(), kSeed));
}

TEST(HeteroGeneratorTest, HonoursPlayerTypesCount) {
  PlayerParams player;
  player.player_types = 1;
  EXPECT_EQ(generate_player_types(player, ServerParams(), kSeed).size(), 1u);
  player.player_types = 0;
  EXPECT_TRUE(generate_player_types(player, ServerParams(), kSeed).empty());
}

TEST(HeteroGeneratorTest, ChoosesSeedLikeRcssserver) {
  PlayerParams player;
  EXPECT_EQ(choose_seed(player, -1), std::nullopt);
  EXPECT_EQ(choose_seed(player, 99), 99);
  player.random_seed = 5;
  EXPECT_EQ(choose_seed(player, 99), 5);
  player.random_seed = 0;
  EXPECT_EQ(choose_seed(player, 99), 0);
}

TEST(HeteroGeneratorTest, UniformRealIsGenerateCanonicalOfTwoWords) {
  std::mt19937 engine(kSeed);
  std::mt19937 words(kSeed);
  const double low = static_cast<double>(words());
  const double high = static_cast<double>(words());
  const double canonical = (low + high * 4294967296.0) / 18446744073709551616.0;
  EXPECT_EQ(uniform_real(engine, -0.1, 0.1), canonical * 0.2 - 0.1);
  EXPECT_EQ(engine, words);
}

#if defined(__GLIBCXX__) || defined(_LIBCPP_VERSION)
TEST(HeteroGeneratorTest, UniformRealMatchesThisStandardLibrary) {
  std::mt19937 ours(12345);
  std::mt19937 theirs(12345);
  std::uniform_real_distribution<double> distribution(-0.0012, 0.0008);
  for (int i = 0; i < 10000; ++i) {
    ASSERT_EQ(uniform_real(ours, -0.0012, 0.0008), distribution(theirs)) << "draw " << i;
  }
}
#endif

}  // namespace
}  // namespace hamr::rcss::params
