// DDS-Security (issue #14, docs/security.md): the added-mass verification case run with the
// built-in plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC) and the files of
// launch_scripts/make_security.sh. One secure run is probed while it goes by participants
// without credentials, with an identity of another CA, and with identities whose permissions
// forbid what they try; its timeseries.csv must be byte-identical to the plain run's.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/ProcessRunner.hpp"

namespace railcosim::testing {
namespace {

namespace fs = std::filesystem;

class SecureRun : public ::testing::Test {
 protected:
  // The keys are made once per test program (openssl takes a few seconds).
  static void SetUpTestSuite() {
    root_ = new fs::path(freshDir("secure"));
    const std::string make = sourceDir() + "/launch_scripts/make_security.sh ";
    const auto a = runCommand(make + (*root_ / "sec").string(), 60);
    const auto b = runCommand(make + (*root_ / "other").string(), 60);
    ok_ = a.exitCode == 0 && b.exitCode == 0;
    if (!ok_) std::cerr << a.output << b.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  void SetUp() override {
    ASSERT_TRUE(ok_) << "make_security.sh failed";
    dir_ = freshDir("secure-run");
    domain_ = randomDomain();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string sec() { return (*root_ / "sec").string(); }
  static std::string other() { return (*root_ / "other").string(); }
  std::string bin(const std::string& name) const {
    return std::string(RAILCOSIM_BIN_DIR) + "/" + name;
  }
  std::string runCaseCommand(const std::string& id, const std::string& out,
                             const std::string& extra) const {
    return "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " + sourceDir() +
           "/cases/verification/added_mass_implicit.yaml --quiet --domain " +
           std::to_string(domain_) + " --run-id " + id + " --output " + (dir_ / out).string() +
           " --set run.t_end_s=2.0 " + extra;
  }
  std::string monitor(const std::string& args) const {
    return bin("railcosim-monitor") + " --domain " + std::to_string(domain_) + " " + args;
  }
  std::string forge(const std::string& id, const std::string& args) const {
    return bin("railcosim_forge") + " --run-id " + id + " --domain " + std::to_string(domain_) +
           " --first-step 0 --last-step 500 --bodies 3 --for-s 3 " + args;
  }

  static fs::path* root_;
  static bool ok_;
  fs::path dir_;
  int domain_ = 0;
};

fs::path* SecureRun::root_ = nullptr;
bool SecureRun::ok_ = false;

TEST_F(SecureRun, MakeSecurityRefusesAnExistingFolderAndKeepsKeysPrivate) {
  const auto again = runCommand(sourceDir() + "/launch_scripts/make_security.sh " + sec(), 30);
  EXPECT_EQ(again.exitCode, 2) << again.output;
  EXPECT_NE(again.output.find("exists"), std::string::npos) << again.output;
  for (const char* key : {"coupler/key.pem", "fluid/key.pem", "dynamics/key.pem", "monitor/key.pem",
                          "private/ca_key.pem"}) {
    const auto perms = fs::status(*root_ / "sec" / key).permissions();
    EXPECT_EQ(perms, fs::perms::owner_read | fs::perms::owner_write) << key;
  }
}

TEST_F(SecureRun, EveryBadSecurityFileIsNamedInOneLineWithExit2) {
  // A copy of the folder with one thing wrong at a time; the forger (any node's option
  // parser) must name the file.
  const fs::path bad = dir_ / "bad";
  const auto probe = [&](const std::string& identity) {
    return runCommand(bin("railcosim_forge") + " --run-id x --domain " + std::to_string(domain_) +
                          " --for-s 0 --security " + bad.string() + " --identity " + identity,
                      30);
  };
  const auto fresh = [&] {
    fs::remove_all(bad);
    fs::copy(sec(), bad, fs::copy_options::recursive);
  };
  struct Case {
    std::function<void()> damage;
    std::string identity, expected;
  };
  const std::vector<Case> cases = {
      {[&] { fs::remove(bad / "governance.smime"); }, "coupler", "governance.smime' is missing"},
      {[&] { fs::remove(bad / "fluid/key.pem"); }, "fluid", "key.pem' is missing"},
      {[&] {
         fs::copy_file(fs::path(other()) / "dynamics/cert.pem", bad / "dynamics/cert.pem",
                       fs::copy_options::overwrite_existing);
       },
       "dynamics", "cert.pem' is not signed by the CA"},
      {[&] {
         fs::copy_file(fs::path(other()) / "monitor/permissions.smime",
                       bad / "monitor/permissions.smime", fs::copy_options::overwrite_existing);
       },
       "monitor", "permissions.smime' is not signed by the CA"},
      {[&] {
         fs::permissions(bad / "coupler/key.pem", fs::perms::group_read, fs::perm_options::add);
       },
       "coupler", "may be read by others"},
      {[&] {}, "nobody", "has no identity 'nobody'"},
      {[&] {
         // A fluid certificate of the right CA that expired in 2020 (openssl ca sets the dates).
         const fs::path w = dir_ / "expired";
         fs::create_directories(w / "db");
         std::ofstream(w / "db/index.txt").close();
         std::ofstream(w / "db/serial") << "1000\n";
         std::ofstream(w / "ca.cnf") << "[ca]\ndefault_ca = rc\n[rc]\ndatabase = db/index.txt\n"
                                        "serial = db/serial\nnew_certs_dir = db\n"
                                        "default_md = sha256\npolicy = pol\n[pol]\n"
                                        "commonName = supplied\n";
         const auto made = runCommand(
             "cd " + w.string() + " && openssl req -new -key " + (bad / "fluid/key.pem").string() +
                 " -subj /O=railcosim/CN=fluid -out x.csr && openssl ca -batch -config ca.cnf"
                 " -cert " +
                 sec() + "/ca.pem -keyfile " + sec() +
                 "/private/ca_key.pem"
                 " -startdate 20200101000000Z -enddate 20200201000000Z -in x.csr -out " +
                 (bad / "fluid/cert.pem").string(),
             30);
         ASSERT_EQ(made.exitCode, 0) << made.output;
       },
       "fluid", "cert.pem' expired on Feb  1 00:00:00 2020 GMT"},
  };
  for (const auto& c : cases) {
    fresh();
    c.damage();
    const auto r = probe(c.identity);
    EXPECT_EQ(r.exitCode, 2) << c.expected << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

TEST_F(SecureRun, OnlyTheRightIdentitiesTakePartAndResultsEqualThePlainRun) {
  const auto plain = runCommand(runCaseCommand("sec-plain", "plain", ""), 120);
  ASSERT_EQ(plain.exitCode, 0) << plain.output;

  // The secure run (1000 steps, about 3 s here) goes in the background; the probes run alongside
  // it, each with its own log.
  const fs::path out = dir_ / "secure";
  const std::string id = "sec-run";
  const auto log = [&](const std::string& name) { return (dir_ / (name + ".log")).string(); };
  const auto bg = [&](const std::string& name, const std::string& cmd) {
    return "(" + cmd + " > " + log(name) + " 2>&1; echo \"exit $?\" >> " + log(name) + ") & ";
  };
  // The monitor identity listens before the run starts: under load its secure handshake can
  // take longer than the whole 2 s run, and coupling reports are not kept for late joiners.
  const std::string script =
      bg("echo_monitor", monitor("--run-id " + id + " --count 1 --timeout 30 --security " + sec() +
                                 " echo railcosim/coupling")) +
      "sleep 0.3; " + runCaseCommand(id, "secure", "--security " + sec()) +
      " & run=$!; sleep 0.3; " + bg("mon_plain", monitor("--run-id \"*\" --timeout 3 nodes")) +
      // (echo a topic the forgers do not write: the plain probes see each other's traffic)
      bg("echo_plain",
         monitor("--run-id " + id + " --count 1 --timeout 3 echo railcosim/coupling")) +
      bg("mon_other", monitor("--run-id \"*\" --timeout 3 --security " + other() + " nodes")) +
      bg("forge_plain", forge(id, "--inputs")) +
      bg("forge_monitor", forge(id, "--security " + sec() + " --identity monitor")) +
      bg("forge_dynamics", forge(id, "--inputs --security " + sec() + " --identity dynamics")) +
      "wait $run; code=$?; wait; exit $code";
  const auto r = runCommand(script, 180);
  ASSERT_EQ(r.exitCode, 0) << r.output << slurp(out / "logs/coupler.log");
  EXPECT_EQ(slurp(dir_ / "plain/timeseries.csv"), slurp(out / "timeseries.csv"));

  // No credentials, or another CA: nothing of the run is discovered or read.
  // (plain monitors do see each other: they list monitors only, never a node of the run)
  const std::string mp = slurp(log("mon_plain"));
  for (const char* role : {"coupler", "fluid", "dynamics"}) {
    EXPECT_EQ(mp.find(role), std::string::npos) << mp;
  }
  EXPECT_NE(slurp(log("echo_plain")).find("exit 3"), std::string::npos) << slurp(log("echo_plain"));
  EXPECT_NE(slurp(log("mon_other")).find("exit 3"), std::string::npos) << slurp(log("mon_other"));
  const std::string fp = slurp(log("forge_plain"));
  EXPECT_NE(fp.find("control readers matched: 0"), std::string::npos) << fp;
  EXPECT_NE(fp.find("loads readers matched: 0"), std::string::npos) << fp;
  // The monitor identity reads (a coupling report arrives) but may not publish control.
  const std::string em = slurp(log("echo_monitor"));
  EXPECT_NE(em.find("exit 0"), std::string::npos) << em << slurp(out / "logs/coupler.log");
  EXPECT_NE(em.find("iterations"), std::string::npos) << em;
  const std::string fm = slurp(log("forge_monitor"));
  EXPECT_NE(fm.find("refused writer railcosim/control"), std::string::npos) << fm;
  // The dynamics identity may publish neither control nor applied loads.
  const std::string fd = slurp(log("forge_dynamics"));
  EXPECT_NE(fd.find("refused writer railcosim/control"), std::string::npos) << fd;
  EXPECT_NE(fd.find("refused writer railcosim/loads/applied"), std::string::npos) << fd;
}

TEST_F(SecureRun, ConformanceDriverTestsNodesOverDdsSecurity) {
  // The driver (identity coupler) and the node (identity dynamics) only meet if both are secure:
  // the built-in adapter, and simple_dynamics_node (its own adapter, docs/security.md §4 layout).
  for (const auto& [node, caseFile] :
       {std::pair<std::string, std::string>{"verification_structure_node",
                                            "cases/verification/added_mass_implicit.yaml"},
        {"simple_dynamics_node", "cases/simple_dynamics/conformance.yaml"}}) {
    const auto r =
        runCommand("RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + sourceDir() +
                       "/conformance/run_conformance.sh " + node + " " + sourceDir() + "/" +
                       caseFile + " --domain " + std::to_string(domain_) + " --security " + sec(),
                   120);
    EXPECT_EQ(r.exitCode, 0) << node << ": " << r.output;
    EXPECT_NE(r.output.find("CONFORMANCE PASSED"), std::string::npos) << node << ": " << r.output;
  }
}

}  // namespace
}  // namespace railcosim::testing
