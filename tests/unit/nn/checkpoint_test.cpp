// Parameter and optimiser save/load round trips; corrupted states are refused.
#include <siglab/nn/checkpoint.hpp>

#include <catch2/catch.hpp>

using namespace siglab;

TEST_CASE("Mlp parameters and Adam state round-trip through bytes", "[nn][checkpoint]") {
  const nn::MlpSpec spec{3, {16, 16}, 2, nn::Activation::relu, nn::Activation::identity};
  nn::Mlp a(spec), b(spec);
  sdk::Rng rng(1);
  a.init(nn::Init::pytorch_default, rng);
  nn::Adam oa(a.params().size(), {}), ob(b.params().size(), {});
  for (float& g : a.grads()) g = 0.5f;
  oa.step(a.params(), a.grads());

  nn::ByteWriter w;
  nn::save_params(w, a);
  nn::save_adam(w, oa);
  w.put<uint64_t>(77);
  const std::vector<uint8_t> bytes = w.take();

  nn::ByteReader r(bytes);
  nn::load_params(r, b);
  nn::load_adam(r, ob);
  CHECK(r.get<uint64_t>() == 77);
  CHECK(r.done());
  CHECK(std::equal(a.params().begin(), a.params().end(), b.params().begin()));
  CHECK(ob.steps() == 1);
  CHECK(ob.first_moment() == oa.first_moment());
  CHECK(ob.second_moment() == oa.second_moment());
}

TEST_CASE("truncated or mis-shaped states throw", "[nn][checkpoint]") {
  nn::Mlp a(nn::MlpSpec{3, {16}, 2}), wide(nn::MlpSpec{3, {32}, 2});
  nn::ByteWriter w;
  nn::save_params(w, a);
  std::vector<uint8_t> bytes = w.take();
  {
    nn::ByteReader r(bytes);
    CHECK_THROWS(nn::load_params(r, wide));
  }
  bytes.resize(bytes.size() - 1);
  nn::ByteReader r(bytes);
  CHECK_THROWS(nn::load_params(r, a));
}
