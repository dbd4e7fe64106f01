<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo of the console (docs/install.md). Validate: appstreamcli validate FILE -->
<component type="desktop-application">
  <id>org.zmpconsole.ZmpConsole</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>ZMP Console</name>
  <summary>Operator console for the sagittal-plane ZMP balance of a biped robot</summary>
  <description>
    <p>
      ZMP Console connects to a small biped robot over a serial or wireless-serial link and
      balances it in the sagittal plane: it shows the zero moment point (ZMP) against its
      reference and the robot's torso, ankle and lateral angles live, lets the operator pick a
      ZMP reference (fixed, Kurt's, shifted, proposed) and tune its parameters while the robot
      walks, and records every session for later analysis.
    </p>
    <p>
      Without a robot, a MuJoCo simulation of the robot speaks the same wire protocol. The
      package also carries zmpctl, the same core on the command line, and zmp-robot-sim, the
      simulated robot on a pseudo-terminal or a TCP port.
    </p>
  </description>
  <launchable type="desktop-id">zmp-console.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>ZMP</keyword>
    <keyword>biped</keyword>
    <keyword>robot</keyword>
    <keyword>balance</keyword>
  </keywords>
  <provides>
    @ZMP_METAINFO_BINARIES@
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="@ZMP_RELEASE_DATE@">
      <description>
        <p>The first package: the console, zmpctl and the simulated robot.</p>
      </description>
    </release>
  </releases>
</component>
