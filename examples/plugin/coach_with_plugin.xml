<?xml version="1.0" encoding="UTF-8"?>
<!-- strategy/trees/coach.xml with one leaf from the example plugin (examples/plugin,
     docs/EXTENDING.md): the Attack Swapper swaps Striker and Assistant only while the ball is in
     the opponents' third. Needs --plugin libvsss_example_plugin.so. -->
<root BTCPP_format="4" main_tree_to_execute="Coach">

  <BehaviorTree ID="Coach">
    <Sequence name="Coach">
      <SubTree ID="RolesSwapperInitializer" _autoremap="true"/>
      <SubTree ID="RolesSwapper" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>

  <!-- Handles the referee's commands: each restart sets the starting roles and the blackboard.
       Between commands it just succeeds. -->
  <BehaviorTree ID="RolesSwapperInitializer">
    <Fallback name="Initializer">
      <ScriptCondition name="NoNewCommand" code="!referee_pending"/>
      <Sequence name="HandleCommand">
        <Fallback name="ChooseStart">
          <Sequence name="OurKickoff">
            <RefereeCommandIs foul="KICKOFF" team="us"/>
            <SetStartingRoles/>
            <Script code="team_state := attacking; use_two_strikers_mode := true; use_penalty_mode := false"/>
          </Sequence>
          <Sequence name="TheirKickoff">
            <RefereeCommandIs foul="KICKOFF" team="them"/>
            <SetStartingRoles/>
            <Script code="team_state := defending; use_two_strikers_mode := false; use_penalty_mode := false"/>
          </Sequence>
          <Sequence name="OurPenalty">
            <RefereeCommandIs foul="PENALTY_KICK" team="us"/>
            <SetStartingRoles/>
            <Script code="team_state := attacking; use_two_strikers_mode := false; use_penalty_mode := true"/>
          </Sequence>
          <Sequence name="TheirPenalty">
            <RefereeCommandIs foul="PENALTY_KICK" team="them"/>
            <SetStartingRoles/>
            <Script code="team_state := defending; use_two_strikers_mode := false; use_penalty_mode := true"/>
          </Sequence>
          <Sequence name="OurGoalKick">
            <RefereeCommandIs foul="GOAL_KICK" team="us"/>
            <SetStartingRoles/>
            <Script code="team_state := defending; use_two_strikers_mode := false; use_penalty_mode := false"/>
          </Sequence>
          <Sequence name="TheirGoalKick">
            <RefereeCommandIs foul="GOAL_KICK" team="them"/>
            <SetStartingRoles/>
            <Script code="team_state := attacking; use_two_strikers_mode := false; use_penalty_mode := false"/>
          </Sequence>
          <Sequence name="FreeBallInTheirHalf">
            <RefereeCommandIs foul="FREE_BALL" half="theirs"/>
            <SetStartingRoles/>
            <Script code="team_state := attacking; use_two_strikers_mode := false; use_penalty_mode := false"/>
          </Sequence>
          <Sequence name="FreeBallInOurHalf">
            <RefereeCommandIs foul="FREE_BALL" half="ours"/>
            <SetStartingRoles/>
            <Script code="team_state := defending; use_two_strikers_mode := false; use_penalty_mode := false"/>
          </Sequence>
          <!-- STOP, GAME_ON and HALT keep the roles as they are. -->
          <RefereeCommandIs name="StopGameOnOrHalt" foul="STOP,GAME_ON,HALT"/>
        </Fallback>
        <Script name="CommandHandled" code="referee_pending := false"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>

  <!-- Figure: Roles Swapper Subtree. -->
  <BehaviorTree ID="RolesSwapper">
    <Fallback name="RolesSwapper">
      <Sequence name="Attacking">
        <ScriptCondition name="IsAttacking" code="team_state == attacking"/>
        <Fallback>
          <ReactiveSequence>
            <ShouldContinueAttacking/>
            <SubTree ID="AttackSwapper" _autoremap="true"/>
          </ReactiveSequence>
          <Sequence name="ToDefense">
            <SwapToDefenseRoles/>
            <Script code="team_state := defending"/>
          </Sequence>
        </Fallback>
      </Sequence>
      <Fallback name="Defending">
        <ReactiveSequence>
          <ShouldContinueDefending/>
          <SubTree ID="DefenseSwapper" _autoremap="true"/>
        </ReactiveSequence>
        <Sequence name="ToAttack">
          <SwapToAttackRoles/>
          <Script code="team_state := attacking"/>
        </Sequence>
      </Fallback>
    </Fallback>
  </BehaviorTree>

  <!-- Figure: Attack state internal swap subtree. -->
  <BehaviorTree ID="AttackSwapper">
    <Fallback name="AttackSwapper">
      <Sequence name="TwoStrikersMode">
        <ScriptCondition code="use_two_strikers_mode == true"/>
        <Sequence>
          <ChangeFromTwoStrikersToOneStriker/>
          <Script code="use_two_strikers_mode := false"/>
        </Sequence>
      </Sequence>
      <Sequence name="PenaltyMode">
        <ScriptCondition code="use_penalty_mode == true"/>
        <Sequence>
          <ChangePenaltyKickerToStriker/>
          <Script code="use_penalty_mode := false"/>
        </Sequence>
      </Sequence>
      <!-- The plugin's leaf: swap Striker and Assistant only while the ball is in their third. -->
      <Sequence name="OnlyInTheirThird">
        <BallInTheirThird/>
        <SwapStrikerAndAssistant/>
      </Sequence>
      <AlwaysSuccess/>
    </Fallback>
  </BehaviorTree>

  <!-- Figure: Defense state internal swap subtree. -->
  <BehaviorTree ID="DefenseSwapper">
    <Fallback name="DefenseSwapper">
      <Sequence name="PenaltyMode">
        <ScriptCondition code="use_penalty_mode == true"/>
        <Sequence>
          <ChangePenaltyDefenderToGoalkeeper/>
          <Script code="use_penalty_mode := false"/>
        </Sequence>
      </Sequence>
      <SwapFullbackAndWingback/>
      <SwapGoalkeeperAndWingback/>
      <AlwaysSuccess/>
    </Fallback>
  </BehaviorTree>

  <!-- The coach's nodes for Groot2: the output of `vsss bt model --coach`. -->
  <TreeNodesModel>
    <Condition ID="BallInTheirThird"/>
    <Action ID="ChangeFromTwoStrikersToOneStriker"/>
    <Action ID="ChangePenaltyDefenderToGoalkeeper"/>
    <Action ID="ChangePenaltyKickerToStriker"/>
    <Condition ID="RefereeCommandIs">
      <input_port name="foul" type="std::string">referee command(s), comma-separated: KICKOFF, ...</input_port>
      <input_port name="team" type="std::string" default="any">us, them or any</input_port>
      <input_port name="half" type="std::string" default="any">free ball's half: ours, theirs or any</input_port>
    </Condition>
    <Action ID="SetStartingRoles"/>
    <Condition ID="ShouldContinueAttacking"/>
    <Condition ID="ShouldContinueDefending"/>
    <Action ID="SwapFullbackAndWingback"/>
    <Action ID="SwapGoalkeeperAndWingback"/>
    <Action ID="SwapStrikerAndAssistant"/>
    <Action ID="SwapToAttackRoles"/>
    <Action ID="SwapToDefenseRoles"/>
  </TreeNodesModel>

</root>
