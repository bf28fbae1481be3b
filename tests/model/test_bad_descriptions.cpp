// Every bad robot description is refused with a message naming the description file, the key
// and the value (and the choices or nearest names where there are some), never a crash.
#include "bad_description_corpus.hpp"
#include "model_test_support.hpp"
#include "wbtune/model/robot_model.hpp"

#include <gmock/gmock.h>

#include <fstream>
#include <sstream>

namespace wbtune::model::test {
namespace {

using ::testing::HasSubstr;

std::string strider_description() {
  std::ifstream in(repo_model("strider_floating.robot.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string model = "model: strider_floating.xml";
  yaml.replace(yaml.find(model), model.size(), "model: " + repo_model("strider_floating.xml"));
  return yaml;
}

class BadDescriptionCorpus : public ::testing::TestWithParam<DescriptionEdit> {};

TEST(BadDescriptionCorpusBase, TheUneditedDescriptionLoads) {
  const std::string file = write_file(scratch_dir() / "good.robot.yaml", strider_description());
  EXPECT_NO_THROW((void)RobotModel::load_description(file));
}

TEST_P(BadDescriptionCorpus, IsRefusedNamingFileKeyAndValue) {
  const DescriptionEdit& c = GetParam();
  std::string yaml = strider_description();
  const std::size_t at = yaml.find(c.from);
  ASSERT_NE(at, std::string::npos) << "test bug: '" << c.from << "' not in the description";
  yaml.replace(at, std::string(c.from).size(), c.to);
  const std::string file = write_file(scratch_dir() / (std::string(c.name) + ".robot.yaml"), yaml);
  try {
    (void)RobotModel::load_description(file);
    FAIL() << "loaded a bad description: " << c.name;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_THAT(message, HasSubstr(std::string(c.name) + ".robot.yaml"));
    for (const std::string& fragment : c.expected) EXPECT_THAT(message, HasSubstr(fragment));
  }
}

INSTANTIATE_TEST_SUITE_P(Strider, BadDescriptionCorpus, ::testing::ValuesIn(bad_description_corpus()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace wbtune::model::test
