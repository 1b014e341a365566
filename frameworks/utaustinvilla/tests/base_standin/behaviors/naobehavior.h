// Stand-in for the base code's behaviors/naobehavior.h (and behavior.h): the NaoBehavior members a subclass uses.
#pragma once

#include <map>
#include <string>

#include "../worldmodel/worldmodel.h"

class Behavior {
 public:
  Behavior();
  virtual ~Behavior();
  virtual std::string Init() = 0;
  virtual std::string Think(const std::string& message) = 0;
  virtual std::string getMonMessage() = 0;
};

// The base code's parameter set enum lives in utwalk's WalkRequestBlock; only its default is used.
struct WalkRequestBlock {
  enum ParamSet { PARAMS_DEFAULT };
};

class NaoBehavior : public Behavior {
 protected:
  const std::map<std::string, std::string>& namedParams;
  WorldModel* worldModel;
  VecPosition me;
  VecPosition ball;

  virtual SkillType selectSkill();
  virtual void beam(double& beamX, double& beamY, double& beamAngle);

  SkillType getWalk(const double& direction, const double& rotation, double speed = 1.0, bool fAllowOver180Turn = false);
  SkillType goToTargetRelative(const VecPosition& targetLoc, const double& targetRot, double speed = 1,
                               bool fAllowOver180Turn = false,
                               WalkRequestBlock::ParamSet paramSet = WalkRequestBlock::PARAMS_DEFAULT);
  SkillType goToTarget(const VecPosition& target);
  SkillType kickBall(const int kickTypeToUse, const VecPosition& target, const double kickVerticalAngle = 0.0);
  void getTargetDistanceAndAngle(const VecPosition& target, double& distance, double& angle);
  bool improperPlayMode();

 public:
  NaoBehavior(const std::string teamName, int uNum, const std::map<std::string, std::string>& namedParams_,
              const std::string& rsg_);
  virtual ~NaoBehavior();

  virtual std::string Init();
  virtual std::string Think(const std::string& message);
  std::string getMonMessage();
};
