"""Does learning lower the entropy of behaviour on CliffWalking? Run:
python examples/protocol_cliffwalking.py --seeds 10"""

from protocol_tabular import main

if __name__ == "__main__":
    main("CliffWalking-v1", episodes=500, every=2000, alpha=0.5, gamma=1.0, eps=0.1)
