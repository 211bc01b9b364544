// The SDK's side of ABI 1.3: the advice's new fields reach the C struct only as far as the host's
// struct_size, the sampler's ordered read is offered only by a host that has it, host callback
// failures carry the host's last_error, and env_steps reads -1 from an older host.
#include <catch2/catch.hpp>

#include <siglab/sdk/plugin.hpp>

#include <cstddef>
#include <cstring>
#include <functional>
#include <string>

namespace {

using siglab::sdk::Error;

// A generator that advises fixed 1.3 values and does nothing else.
class AdvisingGenerator final : public siglab::sdk::Generator {
 public:
  static constexpr const char* name = "advising";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description = "test generator";
  static constexpr const char* config_schema = "{}";
  explicit AdvisingGenerator(const siglab::sdk::Context&) {}
  void train(const siglab::sdk::Sampler&, int64_t) override {}
  siglab::sdk::Advice advise(int64_t) override {
    siglab::sdk::Advice a;
    a.horizon = 5;
    a.imagined_capacity = 4000;
    a.updates_per_step = 20;
    return a;
  }
  void imagine(const siglab::sdk::Sampler&, const siglab::sdk::Policy&, const siglab::sdk::TransitionSink&,
               int64_t) override {}
};

// The advice a host of struct_size `size` gets; the bytes past it stay 0xAB.
siglab_advice advice_for_host(uint32_t size) {
  const siglab_generator_api* api = siglab::sdk::detail::generator_table<AdvisingGenerator>();
  siglab_create_args args{};
  args.struct_size = sizeof args;
  args.abi_version = SIGLAB_ABI_VERSION;
  args.config_json = "{}";
  siglab_instance* h = nullptr;
  REQUIRE(api->create(&args, &h) == SIGLAB_OK);
  siglab_advice a;
  std::memset(&a, 0xAB, sizeof a);
  a.struct_size = size;
  CHECK(api->advise(h, 1, &a) == SIGLAB_OK);
  api->destroy(h);
  return a;
}

// A host callback that fails with a reason, the way the trainer's do.
struct FailingCallbacks {
  std::string why = "imagined transition 3 of 5 has a non-finite reward";
  static const char* last_error(void* c) { return static_cast<FailingCallbacks*>(c)->why.c_str(); }
  siglab_transition_sink sink(uint32_t size) {
    siglab_transition_sink s{sizeof s, this, [](void*, const siglab_batch*) -> siglab_status { return SIGLAB_E_NUMERIC; },
                             &last_error};
    s.struct_size = size;
    return s;
  }
  siglab_policy policy(uint32_t size) {
    siglab_policy p{sizeof p, this,
                    [](void*, const float*, uint32_t, uint32_t, int32_t, float*, uint32_t) -> siglab_status {
                      return SIGLAB_E_INTERNAL;
                    },
                    &last_error};
    p.struct_size = size;
    return p;
  }
  siglab_sampler sampler(uint32_t size) {
    siglab_sampler s{sizeof s,
                     this,
                     [](void*, uint32_t, uint32_t, siglab_batch*) -> siglab_status { return SIGLAB_E_BAD_STATE; },
                     [](void*) -> uint64_t { return 0; },
                     nullptr,
                     [](void*, uint64_t, uint32_t, siglab_batch*) -> siglab_status { return SIGLAB_E_INVALID_ARGUMENT; },
                     &last_error};
    s.struct_size = size;
    return s;
  }
};

std::string message_of(const std::function<void()>& f, siglab_status* status = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (status) *status = e.status();
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST_CASE("the advice's 1.3 fields reach a 1.3 host and stay unwritten for an older one", "[sdk][abi]") {
  const siglab_advice full = advice_for_host(sizeof(siglab_advice));
  CHECK(full.struct_size == sizeof(siglab_advice));
  CHECK((full.horizon == 5 && full.imagined_capacity == 4000 && full.updates_per_step == 20));
  const siglab_advice old = advice_for_host(uint32_t(offsetof(siglab_advice, imagined_capacity)));
  CHECK(old.struct_size == offsetof(siglab_advice, imagined_capacity));
  CHECK(old.horizon == 5);
  CHECK(old.imagined_capacity == 0xABABABABABABABABull);  // a 1.2 host's struct ends before it
  CHECK(old.updates_per_step == 0xABABABABu);
}

TEST_CASE("a host callback's failure carries the host's last_error where its table has one", "[sdk][abi]") {
  FailingCallbacks f;
  siglab_batch b{};
  siglab_status status = SIGLAB_OK;
  const siglab_transition_sink sink = f.sink(sizeof(siglab_transition_sink));
  CHECK(message_of([&] { siglab::sdk::TransitionSink(&sink).append(b); }, &status) ==
        "host callback failed: sink.append: imagined transition 3 of 5 has a non-finite reward");
  CHECK(status == SIGLAB_E_NUMERIC);
  // A 1.2 host's sink ends before last_error: the message is the call's name alone.
  const siglab_transition_sink old = f.sink(uint32_t(offsetof(siglab_transition_sink, last_error)));
  CHECK(message_of([&] { siglab::sdk::TransitionSink(&old).append(b); }) == "host callback failed: sink.append");
  f.why = "algorithm 'sac': act: NaN in the observation";
  const siglab_policy policy = f.policy(sizeof(siglab_policy));
  float o = 0, a = 0;
  CHECK(message_of([&] { siglab::sdk::Policy(&policy).act(&o, 1, 1, false, &a, 1); }) ==
        "host callback failed: policy.act: algorithm 'sac': act: NaN in the observation");
  f.why = "";  // an empty reason adds nothing
  CHECK(message_of([&] { siglab::sdk::Policy(&policy).act(&o, 1, 1, false, &a, 1); }) == "host callback failed: policy.act");
  f.why = "sample: the buffer holds no transition yet";
  const siglab_sampler sampler = f.sampler(sizeof(siglab_sampler));
  CHECK(message_of([&] { siglab::sdk::Sampler(&sampler).sample(4); }, &status) ==
        "host callback failed: sampler.sample: sample: the buffer holds no transition yet");
  CHECK(status == SIGLAB_E_BAD_STATE);
}

TEST_CASE("sampler.read is offered only by a 1.3 host, and an older one's is SIGLAB_E_UNSUPPORTED", "[sdk][abi]") {
  FailingCallbacks f;
  f.why = "read: transitions [8, 11) of the 10 stored";
  const siglab_sampler s13 = f.sampler(sizeof(siglab_sampler));
  CHECK(siglab::sdk::Sampler(&s13).can_read());
  siglab_status status = SIGLAB_OK;
  CHECK(message_of([&] { siglab::sdk::Sampler(&s13).read(8, 3); }, &status) ==
        "host callback failed: sampler.read: read: transitions [8, 11) of the 10 stored");
  CHECK(status == SIGLAB_E_INVALID_ARGUMENT);
  // The read pointer is set, but a 1.2 host's struct_size ends before it: never called.
  const siglab_sampler s12 = f.sampler(uint32_t(offsetof(siglab_sampler, read)));
  CHECK_FALSE(siglab::sdk::Sampler(&s12).can_read());
  CHECK_THAT(message_of([&] { siglab::sdk::Sampler(&s12).read(0, 1); }, &status),
             Catch::Contains("sampler.read: this host cannot read its buffer in order"));
  CHECK(status == SIGLAB_E_UNSUPPORTED);
  siglab_sampler null_read = f.sampler(sizeof(siglab_sampler));
  null_read.read = nullptr;
  CHECK_FALSE(siglab::sdk::Sampler(&null_read).can_read());
}

TEST_CASE("sdk::Host::env_steps asks a 1.3 host and reads -1 from an older one or none", "[sdk][abi]") {
  siglab_host host{};
  host.struct_size = sizeof host;
  host.abi_version = SIGLAB_ABI_VERSION;
  int64_t steps = 1234;
  host.context = &steps;
  host.env_steps = [](void* c) { return *static_cast<int64_t*>(c); };
  CHECK(siglab::sdk::Host(&host).env_steps() == 1234);
  host.struct_size = uint32_t(offsetof(siglab_host, env_steps));
  CHECK(siglab::sdk::Host(&host).env_steps() == -1);
  host.struct_size = sizeof host;
  host.env_steps = nullptr;
  CHECK(siglab::sdk::Host(&host).env_steps() == -1);
  CHECK(siglab::sdk::Host().env_steps() == -1);
}
