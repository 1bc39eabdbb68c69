import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from events import *
d=get(sys.argv[1]); t=d['t']
for leg in ['LF','RF']:
    x=d[leg+'_foot_x']; vx=d['torso_vx']
    for name,(a,b) in [('A',(0,0.3)),('B',(0.3,0.59))]:
        R=[]
        for i,j,s in liftoffs(d,leg):
            ph,_=rg_phase(d,leg,i)
            if not s or not (a<=ph<b) or d[leg+'_swing_law'][i]>0.5: continue
            R.append([(x[j]-x[i-6])*1000,(x[i-6]-x[i-12])*1000,d[leg+'_shoulder_angle'][i],d[leg+'_elbow_angle'][i],d[leg+'_wrist_angle'][i],
                      d[leg+'_shoulder_torque'][i-6],d[leg+'_elbow_torque'][i-6],d[leg+'_wrist_torque'][i-6]])
        R=np.array(R)
        print('%s cluster %s n=%d: foot x moves %.1f mm from 30 ms before lift-off to touch-down (%.1f mm in the 30 ms before that); angles sh %.2f el %.2f wr %.2f; torques 30ms before: sh %.2f el %.2f wr %.2f'%((leg,name,len(R))+tuple(R.mean(0))))
    # for reference: foot x motion over a 30 ms window in mid-stance without lift-off
