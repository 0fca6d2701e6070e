#include "dynamics_node/app/MakeDynamicsModel.hpp"

#include <iostream>

#include <spdlog/spdlog.h>

#include "dynamics_node/config/DynamicsCaseReader.hpp"
#include "dynamics_node/core/track/ChinaBallastlessSpectrum.hpp"
#include "dynamics_node/core/track/GermanSpectrum.hpp"
#include "dynamics_node/core/track/IrregularityGenerator.hpp"
#include "dynamics_node/io/ContactTableCache.hpp"
#include "dynamics_node/io/IrregularityCsv.hpp"

namespace railcosim::dynamics::app {

std::shared_ptr<const track::TrackIrregularity> makeIrregularity(
    const config::IrregularitySpec& spec) {
  using Source = config::IrregularitySpec::Source;
  if (spec.source == Source::None || spec.scale == 0.0) return nullptr;
  track::IrregularitySample sample;
  if (spec.source == Source::Csv) {
    sample = spec.csvSample ? *spec.csvSample : io::IrregularityCsv::read(spec.file);
  } else {
    std::unique_ptr<track::IrregularitySpectrum> s;
    if (spec.spectrum == "german-low") {
      s = std::make_unique<track::GermanSpectrum>(track::GermanSpectrum::Level::Low);
    } else if (spec.spectrum == "german-high") {
      s = std::make_unique<track::GermanSpectrum>(track::GermanSpectrum::Level::High);
    } else {
      s = std::make_unique<track::ChinaBallastlessSpectrum>();
    }
    sample = track::IrregularityGenerator::generate(*s, spec.generation);
  }
  for (const track::Component comp : track::kComponents) {
    const auto c = static_cast<std::size_t>(comp);
    const bool lateral = comp == track::Component::Alignment || comp == track::Component::Gauge;
    const double factor = lateral && !spec.lateral ? 0.0 : spec.scale;
    for (double& v : sample.value[c]) v *= factor;
    for (double& v : sample.slope[c]) v *= factor;
  }
  return std::make_shared<const track::TrackIrregularity>(std::move(sample));
}

std::shared_ptr<const vehicle::WheelRailSetup> makeWheelRail(const vehicle::WheelRailSpec& spec) {
  const io::ContactTableCache cache(
      io::ContactTableCache::folderFromEnvironment(),
      [](io::ContactTableCache::Level level, const std::string& text) {
        if (level == io::ContactTableCache::Level::Warning) {
          spdlog::warn("{}", text);
        } else {
          spdlog::info("{}", text);
        }
      });
  return std::make_shared<const vehicle::WheelRailSetup>(spec, &cache);
}

std::unique_ptr<vehicle::TrainDynamicsModel> makeTrainModel(const config::DynamicsCase& dc) {
  auto wheelRail = makeWheelRail(dc.train.wheelRail);
  return std::make_unique<vehicle::TrainDynamicsModel>(
      dc.train, wheelRail, makeIrregularity(dc.irregularity), dc.settings);
}

std::unique_ptr<core::DynamicsModel> makeDynamicsModel(const railcosim::config::CaseDocument& doc) {
  auto model = makeTrainModel(config::readDynamicsCase(doc));
  model->setSummaryStream(&std::cout);  // end-of-run indices into the node's log
  return model;
}

}  // namespace railcosim::dynamics::app
