"""The simulated world's physical constants and noise levels, in one frozen dataclass.

Every number the sensor models use lives here, in SI units unless its name says otherwise, with
its physical meaning. None of them was tuned to make an accuracy come out at the paper's value:
they are what a tabletop with a Kinect-like depth camera, a cheap microphone and a humanoid's
capacitive fingertips would plausibly give.

The robot frame is that of ROS REP 103: x forward (away from the robot), y to the robot's left,
z up. Its origin lies on the table top, below the robot's waist, so the table is the plane
``z = table_height_m``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType

from ..errors import ParameterError
from .annotators import Annotators

__all__ = ["DEFAULT_SENSORS", "ICUB", "SENSOR_SETS", "WorldParameters", "sensor_parameters"]


@dataclass(frozen=True)
class WorldParameters:
    """Setup, physics and noise of the simulated tabletop world.

    Depth camera
    ------------
    camera_position_m : tuple of 3 floats
        Optical centre of the depth camera in the robot frame (metres); also the recordings'
        ``sensor_origin``. Above and behind the table, like the paper's Kinect.
    camera_target_m : tuple of 3 floats
        The point the optical axis goes through (middle of the workspace on the table).
    camera_fov_rad : float
        Horizontal field of view (Kinect: 57 degrees).
    camera_resolution_px : int
        Pixels across the horizontal field of view (Kinect: 640); pixels are sampled at
        random sub-pixel positions, one ray each.
    cloud_points : int
        How many points of the object's surface the segmented cloud keeps, drawn as random
        pixels over the object's image (PCL would voxel-downsample to a similar count).
    range_noise_m : float
        Standard deviation of the measured range along each viewing ray at 1 m (metres); it
        grows with the square of the range, as a structured-light sensor's does (Kinect:
        about 1.6 mm at 1 m, 4 cm at 5 m; Khoshelham and Elberink, Sensors 2012), so about
        0.7 mm at the objects' 0.65 m.
    segmentation_margin_m : float
        Points closer than this to the table plane go with the plane when the table is
        segmented away (RANSAC plane inlier distance).
    workspace_x_m, workspace_y_m : tuple of 2 floats
        Where on the table an object is placed, uniformly at random: the area the arm reaches.
    box_yaw_rad : float
        The orientation of every box about the vertical (the paper keeps one orientation per
        noun); 0 puts a box's width along y. Cylinders, cups and balls stand upright.
    table_height_m : float
        Height of the table top in the robot frame.

    Shaking and microphone
    ----------------------
    sample_rate : int
        Microphone samples per second.
    shake_duration_s, shake_frequency_hz, shake_amplitude_m : float
        The shake: a horizontal sinusoid of this frequency and peak displacement, ramped in
        and out over ``shake_ramp_s``.
    shake_ramp_s : float
        Raised-cosine ramp at each end of the shake.
    silence_s : float
        Recording before and after the shake (background only).
    motor_noise_rms : float
        RMS level (full scale = 1) of the arm's motor and gearbox noise at the shake's peak
        speed; it follows the arm's speed and grows with the load (``1 + mass / 1 kg``).
    motor_noise_cutoff_hz : float
        The motor noise is low-pass (second-order Butterworth) below this frequency.
    mic_noise_rms : float
        RMS level of the room's and the microphone's own broadband noise.
    release_acceleration_m_s2 : float
        Loose contents leave the wall they rest on when the container's acceleration exceeds
        this (static friction of a bead in a plastic box, about 0.4 g).
    impact_probability : float
        Chance that a given loose item hits a wall in a given half cycle of the shake.
    impact_jitter_s : float
        Standard deviation of the impact times about the deterministic flight time.
    impact_gain : float
        Microphone output (full scale) per unit of impact impulse (kg m/s) on a rigid wall.
    click_gain : float
        Level of an item's own click relative to the wall's ringing for the same impulse.
    soft_wall_modulus_pa : float
        A wall of this Young's modulus radiates half as well as a rigid one (modulus
        ``E`` radiates with weight ``E / (E + soft_wall_modulus_pa)``): soft walls absorb an
        impact instead of ringing, and muffle the clicks inside them.
    mode_constant : float
        Lowest wall mode ``f1 = mode_constant * sqrt(E / rho) * wall / size**2`` (bending of
        a panel of the body's median extent; about pi / sqrt(12 (1 - nu²)) = 1 for a simply
        supported square plate), clipped to the microphone's band.
    adc_bits : int
        Resolution of the sound card; samples are rounded to it and clipped to [-1, 1].
    room_noise_rms : float
        RMS level of the room's pink noise (ventilation, fans, voices farther off) at an open
        microphone; 0: none (the ``ideal`` and ``kinect`` sets).
    room_noise_spread : float
        The room noise's level varies from trial to trial, log-uniformly over this many
        decades about ``room_noise_rms``.

    Grasp and fingertips
    --------------------
    tactile_rate_hz : float
        Samples per second of the fingertip and joint streams.
    grasp_duration_s : float
        Length of the fingertip and joint recordings, from the hand starting to close.
    hand_open_aperture_m : float
        Distance between thumb and fingers with the finger joints at 0 rad (hand open).
    pregrasp_clearance_m : float
        The hand pre-shapes to the object's width plus this before it closes (the paper's robot
        grasps "based on the data from the visual features").
    finger_speed_m_s : float
        Fastest closing speed of the aperture.
    grasp_force_n : float
        Total force of index and middle finger that the controller holds on an object of no
        weight; it adds what friction needs to hold the object's weight,
        ``m g / (2 friction_coefficient)``.
    friction_coefficient : float
        Fingertip–object friction.
    grasp_gain_m_per_s_n : float
        Force controller gain: closing speed per newton of force error.
    finger_share_spread : float
        The index finger carries a share of the force uniform in ``0.5 +- spread`` per grasp,
        the middle finger the rest.
    finger_spacing_m : float
        The middle finger touches this far below the index finger (which touches at half the
        object's height).
    fingertip_radius_m : float
        Radius of curvature of a fingertip (iCub: about 7 mm).
    fingertip_modulus_pa : float
        Young's modulus of the fingertip's silicone skin.
    poisson_ratio : float
        Poisson's ratio of fingertip and object alike.
    relaxation_time_s : float
        Time constant of a material's stress relaxation under a held indentation; the relaxed
        fraction of the force is the material's loss factor (capped at 0.5).
    tactile_time_constant_s : float
        First-order lag of the capacitive taxels.
    tactile_noise_kpa : float
        Standard deviation of a fingertip reading (kPa), independent per sample.
    tactile_saturation_kpa : float
        Largest reading a taxel gives.
    tactile_counts : int
        Whole counts between no touch and ``tactile_saturation_kpa`` (0: a continuous
        reading). The iCub's taxels report 8-bit values, about 235 counts from no touch.
    tactile_gain_spread : float
        Standard deviation of the log of a fingertip's sensitivity per grasp (where the contact
        falls on its 12 overlapping taxels); 0: none.
    tactile_drift_kpa, tactile_drift_rate_kpa_s : float
        Standard deviations of the baseline's offset per grasp and of its drift rate (the
        thermal drift left after compensation); 0: none.

    Joint encoders
    --------------
    finger_length_m : float
        Distance from a finger's proximal joint to its fingertip: the joint turns by
        ``(closing of the aperture) / (2 finger_length_m)`` radians.
    encoder_noise_rad : float
        Standard deviation of a joint reading (the magnetic sensor's noise), radians.
    encoder_resolution_rad : float
        Quantisation step of a joint reading (12 bits over a turn).
    encoder_offset_rad : float
        Standard deviation of a joint sensor's calibration offset per grasp; 0: none.

    Objects
    -------
    shape_variety : bool
        Draw each object's form among its noun's variants (tapered and bottle-shaped
        cylinders, tapered cups, squashed balls, boxes of varied aspect;
        :mod:`coconcepts.world.variety`); False: the geometric primitives.
    cup_handles : bool
        A probe, off in every sensor set: each straight cup (a mug) gets a handle, a C-shaped
        strip of its own material drawn after everything else the object draws
        (:mod:`coconcepts.world.handles`); the body, its width and its poles stay as drawn.
    cup_handle_yaw_rad : float or None
        The handles' direction about the vertical, from the object frame's x (away from the
        robot); None: uniform, drawn per mug.
    test_makeup : {"varied", "as_learning"}
        ``"varied"`` (``ideal`` and ``kinect``): the test objects of
        :data:`~coconcepts.world.catalogue.TEST_MAKEUP`, kinds rare or absent in learning
        among them. ``"as_learning"`` (``icub``, since 25 December 2026: its calibration's
        nouns, docs/world.md): each noun's five test objects take the poles of
        its learning objects, spread evenly over them (test object ``j`` of a noun with ``L``
        learning objects those of its learning object ``floor((2 j + 1) L / 10)``), as a
        collection "arbitrarily divided into two equal groups" (the paper, Sect. III) would
        give; the bodies are drawn afresh (:mod:`coconcepts.world.catalogue`).

    Labels
    ------
    label_model : {"threshold", "annotators"}
        ``"threshold"``: the poles follow from the bodies by the thresholds of
        :mod:`coconcepts.world.bodies`, over drawn ranges that leave gaps around them.
        ``"annotators"``: bodies are drawn across the thresholds and simulated annotators give
        the poles with a graded boundary (:mod:`coconcepts.world.annotators`).
    annotators : Annotators
        The annotators' boundaries (used with ``label_model="annotators"``).

    Examples
    --------
    >>> from dataclasses import replace
    >>> noisier = replace(WorldParameters(), range_noise_m=0.005)
    >>> noisier.range_noise_m, WorldParameters().range_noise_m
    (0.005, 0.0016)
    """

    # depth camera
    camera_position_m: tuple[float, float, float] = (0.0, 0.0, 0.55)
    camera_target_m: tuple[float, float, float] = (0.40, 0.0, 0.0)
    camera_fov_rad: float = 0.995
    camera_resolution_px: int = 640
    cloud_points: int = 3000
    range_noise_m: float = 0.0016
    segmentation_margin_m: float = 0.004
    workspace_x_m: tuple[float, float] = (0.32, 0.46)
    workspace_y_m: tuple[float, float] = (-0.12, 0.12)
    box_yaw_rad: float = 0.0
    table_height_m: float = 0.0
    # Kinect depth model
    depth_model: str = "ideal"
    projector_baseline_m: float = 0.075
    inverse_depth_step_per_m: float = 2.85e-3
    axial_noise_m: tuple[float, float, float] = (0.0012, 0.0019, 0.4)
    axial_angle_noise_m: float = 0.0001
    lateral_noise_px: tuple[float, float] = (0.8, 0.035)
    cluster_tolerance_m: float = 0.02
    grasp_from_cloud: bool = False
    # shaking and microphone
    sample_rate: int = 16000
    shake_duration_s: float = 1.5
    shake_frequency_hz: float = 3.0
    shake_amplitude_m: float = 0.04
    shake_ramp_s: float = 0.15
    silence_s: float = 0.1
    motor_noise_rms: float = 0.01
    motor_noise_cutoff_hz: float = 400.0
    mic_noise_rms: float = 0.002
    release_acceleration_m_s2: float = 4.0
    impact_probability: float = 0.8
    impact_jitter_s: float = 0.006
    impact_gain: float = 60.0
    click_gain: float = 0.5
    soft_wall_modulus_pa: float = 1e6
    mode_constant: float = 1.0
    adc_bits: int = 16
    room_noise_rms: float = 0.0
    room_noise_spread: float = 0.0
    # grasp and fingertips
    tactile_rate_hz: float = 100.0
    grasp_duration_s: float = 2.0
    hand_open_aperture_m: float = 0.14
    pregrasp_clearance_m: float = 0.02
    finger_speed_m_s: float = 0.05
    grasp_force_n: float = 1.5
    friction_coefficient: float = 0.6
    grasp_gain_m_per_s_n: float = 0.02
    finger_share_spread: float = 0.05
    finger_spacing_m: float = 0.02
    fingertip_radius_m: float = 0.007
    fingertip_modulus_pa: float = 5e5
    poisson_ratio: float = 0.4
    relaxation_time_s: float = 0.5
    tactile_time_constant_s: float = 0.02
    tactile_noise_kpa: float = 1.0
    tactile_saturation_kpa: float = 300.0
    tactile_counts: int = 0
    tactile_gain_spread: float = 0.0
    tactile_drift_kpa: float = 0.0
    tactile_drift_rate_kpa_s: float = 0.0
    # joint encoders
    finger_length_m: float = 0.05
    encoder_noise_rad: float = 0.002
    encoder_resolution_rad: float = 0.0015
    encoder_offset_rad: float = 0.0
    # objects
    shape_variety: bool = False
    cup_handles: bool = False
    cup_handle_yaw_rad: float | None = None
    test_makeup: str = "varied"
    # labels
    label_model: str = "threshold"
    annotators: Annotators = field(default_factory=Annotators)


#: The iCub's sensors as far as published figures go (docs/world.md cites each), with the
#: Kinect of ``kinect``, people's graded labels, objects of varied form, and test objects of the
#: learning objects' kinds (the paper's 40 objects "arbitrarily divided into two equal groups");
#: calibrated on perception's confidence (``benchmarks/calibrate_world.py``), never on Fig. 5a.
ICUB = WorldParameters(
    depth_model="kinect",
    grasp_from_cloud=True,
    room_noise_rms=0.004,
    room_noise_spread=1.0,
    tactile_noise_kpa=2.0,
    tactile_counts=235,
    tactile_gain_spread=0.3,
    tactile_drift_kpa=3.0,
    tactile_drift_rate_kpa_s=1.0,
    encoder_noise_rad=0.005,
    encoder_resolution_rad=0.0175,
    encoder_offset_rad=0.02,
    label_model="annotators",
    shape_variety=True,
    test_makeup="as_learning",
)

#: The named sensor sets of ``coconcepts reproduce --sensors``: the ideal world; the paper's
#: Kinect as it is known to suffer (its artefacts, a grasp aimed from the cloud); and ``icub``,
#: the Kinect with the iCub's skin, encoders, a room's noise and people's graded labels.
SENSOR_SETS = MappingProxyType(
    {
        "ideal": WorldParameters(),
        "kinect": WorldParameters(depth_model="kinect", grasp_from_cloud=True),
        "icub": ICUB,
    }
)


#: The sensor set of ``coconcepts reproduce`` and ``coconcepts simulate`` unless told otherwise
#: (docs/world.md says why).
DEFAULT_SENSORS = "icub"


def sensor_parameters(name: str | None = None) -> WorldParameters:
    """The :class:`WorldParameters` of a named sensor set (``"ideal"``, ``"kinect"``, ``"icub"``; None: the default).

    Raises
    ------
    ParameterError
        For an unknown name.

    Examples
    --------
    >>> sensor_parameters("kinect").depth_model
    'kinect'
    """
    name = DEFAULT_SENSORS if name is None else name
    if name not in SENSOR_SETS:
        raise ParameterError(f"unknown sensor set {name!r}; choose one of {', '.join(SENSOR_SETS)}")
    return SENSOR_SETS[name]
