// Model texts broken one edit at a time: each edit must be refused with an error naming its problem.
#ifndef SPLASH_TESTS_REFUSED_EDITS_HPP
#define SPLASH_TESTS_REFUSED_EDITS_HPP

#include <splash/model.hpp>

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

struct RefusedEdit {
  const char* from;     ///< text of the valid model to replace (must occur in it)
  const char* to;       ///< what replaces it
  const char* message;  ///< what the ModelFileError must say
};

/// Applies each edit alone to `text` and expects Model::from_toml to throw ModelFileError with its message.
inline void expect_each_edit_refused(const std::string& text, std::initializer_list<RefusedEdit> edits) {
  for (const RefusedEdit& edit : edits) {
    std::string broken = text;
    const auto at = broken.find(edit.from);
    ASSERT_NE(at, std::string::npos) << edit.from;
    broken.replace(at, std::string(edit.from).size(), edit.to);
    try {
      splash::Model::from_toml(broken, "broken.toml");
      ADD_FAILURE() << "accepted: " << edit.to;
    } catch (const splash::ModelFileError& e) {
      EXPECT_NE(std::string(e.what()).find(edit.message), std::string::npos) << e.what();
    }
  }
}

#endif
